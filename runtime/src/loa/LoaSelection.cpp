// SPDX-License-Identifier: MIT
#include "LoaSelection.h"

#include <algorithm>
#include <cmath>

namespace loamap::loa {

float contribution(const Range &r, float d) {
    if (d < r[0] || d > r[3]) return 0.0f;
    if (d < r[1]) return (d - r[0]) / std::max(r[1] - r[0], 1e-3f);
    if (d <= r[2]) return 1.0f;
    return (r[3] - d) / std::max(r[3] - r[2], 1e-3f);
}

Range rangeOf(const pack::Manifest &m, const LoaOptions &o, std::uint32_t loa) {
    if (!o.rangeOverrides.empty() && loa < o.rangeOverrides.size()) return o.rangeOverrides[loa];
    return m.loas[loa].rangeM;
}

TileDistance tileDistance(const glm::dvec3 &e, const std::array<float, 6> &b) {
    const glm::dvec3 nearest(std::clamp(e.x, double(b[0]), double(b[3])),
                             std::clamp(e.y, double(b[1]), double(b[4])), 0.0);
    const double far = std::hypot(std::max(std::abs(e.x - b[0]), std::abs(e.x - b[3])),
                                  std::max(std::abs(e.y - b[1]), std::abs(e.y - b[4])), e.z);
    return {glm::distance(e, nearest), far};
}

std::vector<CityTile> cityTilesInView(const pack::Manifest &m, const LoaOptions &o,
                                      const glm::dvec3 &eyeEnu, const Frustum &frustum,
                                      const Bend &bend) {
    std::vector<CityTile> out;
    for (std::uint32_t i = 0; i < m.tiles.size(); ++i) {
        const pack::TileEntry &t = m.tiles[i];
        if (t.loa == pack::kTerrainLoa || t.loa >= m.loas.size()) continue;
        if (!bentBoxInFrustum(frustum, t.boundsM, bend)) continue;
        const TileDistance d = tileDistance(eyeEnu, t.boundsM);
        const Range r = rangeOf(m, o, t.loa);
        if (d.farM < r[0] || d.nearM > r[3]) continue;
        out.push_back({i, d.nearM, d.farM});
    }
    return out;
}

bool meetsBlendZone(const Range &r, double nearM, double farM) {
    const bool rising = farM >= r[0] && nearM <= r[1] && r[1] > r[0];
    const bool falling = farM >= r[2] && nearM <= r[3] && r[3] > r[2];
    return rising || falling;
}

} // namespace loamap::loa
