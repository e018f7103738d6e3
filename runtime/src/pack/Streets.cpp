// SPDX-License-Identifier: MIT
#include <loamap/pack/Format.h>
#include <loamap/pack/Streets.h>

namespace loamap::pack {

bool streetPoints(const RoadNetwork &network, std::span<const std::uint32_t> runs,
                  std::vector<std::array<float, 3>> &points, std::uint64_t &budget) {
    const bool heights = network.nodeHeightsM.size() == network.nodesM.size();
    for (std::uint32_t run : runs) {
        const std::uint32_t k = run & ~kLabelRoadReversed;
        if (k >= network.roads.size()) return false;
        const std::vector<std::uint32_t> &nodes = network.roads[k].nodes;
        const bool back = run & kLabelRoadReversed;
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            const std::uint32_t node = nodes[back ? nodes.size() - 1 - i : i];
            if (node >= network.nodesM.size()) return false;
            const std::array<float, 3> p{network.nodesM[node][0], network.nodesM[node][1],
                                         heights ? network.nodeHeightsM[node] : 0.0f};
            if (points.empty() || points.back() != p) points.push_back(p);
            if (points.size() > kMaxLabelPoints || budget == 0) return false;
            --budget;
        }
    }
    return true;
}

} // namespace loamap::pack
