// SPDX-License-Identifier: MIT
// The spatial order features are numbered in (Morton / Z-order).
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace loamap::prep {

/** Morton (Z-order) key of a point in the box: features numbered in this order are near their
 *  id neighbours, so the pack's id, bounds and vertex deltas stay small. */
std::uint64_t mortonKey(glm::dvec2 p, const std::array<double, 4> &box);

/** Indices of `items` in Morton order of `centre(item)`. */
template <typename T, typename Centre>
std::vector<std::size_t> spatialOrder(const std::vector<T> &items, const std::array<double, 4> &box,
                                      Centre centre) {
    std::vector<std::pair<std::uint64_t, std::size_t>> keyed(items.size());
    for (std::size_t i = 0; i < items.size(); ++i)
        keyed[i] = {mortonKey(centre(items[i]), box), i};
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::size_t> order(items.size());
    for (std::size_t i = 0; i < keyed.size(); ++i)
        order[i] = keyed[i].second;
    return order;
}

inline glm::dvec2 boxCentre(const std::array<double, 4> &b) {
    return {0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3])};
}

} // namespace loamap::prep
