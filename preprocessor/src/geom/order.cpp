// SPDX-License-Identifier: MIT
#include "geom/order.h"

#include <algorithm>

namespace loamap::prep {

std::uint64_t mortonKey(glm::dvec2 p, const std::array<double, 4> &box) {
    auto cell = [](double v, double lo, double hi) {
        const double t = hi > lo ? (v - lo) / (hi - lo) : 0.0;
        return std::uint32_t(std::clamp(t, 0.0, 1.0) * 65535.0);
    };
    const std::uint32_t x = cell(p.x, box[0], box[2]), y = cell(p.y, box[1], box[3]);
    std::uint64_t key = 0;
    for (int b = 15; b >= 0; --b)
        key = (key << 2) | (((y >> b) & 1u) << 1) | ((x >> b) & 1u);
    return key;
}

} // namespace loamap::prep
