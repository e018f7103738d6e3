// SPDX-License-Identifier: MIT
// The road network of the pack: every highway's centreline, cut to the extent,
// through nodes shared where ways share an OSM node (their projected coordinates are equal),
// with class, name, ref, one-way and the LOAs that draw it.
#include "features/roadnetwork.h"

#include "generalize/loascale.h"
#include "geom/order.h"
#include "io/DemReader.h"
#include "model/model.h"

#include <loamap/pack/Format.h>

#include <map>
#include <numeric>
#include <optional>

namespace loamap::prep {

namespace {

bool inside(const std::array<double, 4> &b, glm::dvec2 p) {
    return p.x >= b[0] && p.y >= b[1] && p.x <= b[2] && p.y <= b[3];
}

// Two nodes one after the other on a road that the pack's grid puts in one place become one
// (contracting an edge keeps every connection), renumbered in the order roads first name
// them; a road left with fewer than two nodes goes.
void contractCoincident(pack::RoadNetwork &net) {
    std::vector<std::uint32_t> root(net.nodesM.size());
    std::iota(root.begin(), root.end(), 0u);
    auto find = [&](std::uint32_t a) {
        while (root[a] != a)
            a = root[a] = root[root[a]];
        return a;
    };
    bool any = false;
    for (const pack::NetworkRoad &r : net.roads)
        for (std::size_t i = 1; i < r.nodes.size(); ++i)
            if (net.nodesM[r.nodes[i - 1]] == net.nodesM[r.nodes[i]]) {
                const std::uint32_t a = find(r.nodes[i - 1]), b = find(r.nodes[i]);
                if (a != b) root[std::max(a, b)] = std::min(a, b), any = true;
            }
    if (!any) return;
    constexpr std::uint32_t kNone = ~0u;
    std::vector<std::uint32_t> number(net.nodesM.size(), kNone);
    std::vector<std::array<float, 2>> nodes;
    std::vector<pack::NetworkRoad> roads;
    for (pack::NetworkRoad &r : net.roads) {
        std::vector<std::uint32_t> kept;
        for (std::uint32_t n : r.nodes) {
            std::uint32_t &k = number[find(n)];
            if (k == kNone) k = std::uint32_t(nodes.size()), nodes.push_back(net.nodesM[n]);
            if (kept.empty() || kept.back() != k) kept.push_back(k);
        }
        if (kept.size() < 2) continue;
        r.nodes = std::move(kept);
        roads.push_back(std::move(r));
    }
    net.nodesM = std::move(nodes);
    net.roads = std::move(roads);
}

} // namespace

pack::RoadNetwork buildRoadNetwork(const SourceData &data,
                                   const std::vector<pack::Feature> &features,
                                   const TerrainGrid *terrain, bool crossings) {
    std::map<std::int64_t, std::pair<int, int>> loas; // OSM way -> first, last LOA drawn
    for (const pack::Feature &f : features)
        if (f.kind == pack::FeatureKind::Road && f.styleClass < pack::kRoadOutlineStyle &&
            f.osmId != 0) {
            auto [it, added] = loas.try_emplace(f.osmId, f.loa, f.lastLoa);
            if (!added)
                it->second = {std::min<int>(it->second.first, f.loa),
                              std::max<int>(it->second.second, f.lastLoa)};
        }
    pack::RoadNetwork net;
    // Ways meet where their points coincide to kNodeKeyM; the node lies where the pack stores
    // it, on the coarser kRoadQuantumM grid (two nodes may share a place there and stay two).
    constexpr double kNodeKeyM = 0.1;
    std::map<std::pair<std::int64_t, std::int64_t>, std::uint32_t> nodeAt;
    using Key = std::pair<std::int64_t, std::int64_t>;
    auto stored = [](std::int64_t k) {
        return float(double(std::llround(double(k) * kNodeKeyM / pack::kRoadQuantumM)) *
                     pack::kRoadQuantumM);
    };
    auto node = [&](const Key &key) {
        auto [it, added] = nodeAt.try_emplace(key, std::uint32_t(net.nodesM.size()));
        if (added) net.nodesM.push_back({stored(key.first), stored(key.second)});
        return it->second;
    };
    const auto order = spatialOrder(data.roads, data.boundsM, [](const Road &r) {
        return r.line.empty() ? glm::dvec2(0.0) : 0.5 * (r.line.front() + r.line.back());
    });
    for (const std::size_t ri : order) {
        const Road &r = data.roads[ri];
        if (r.styleClass > 5 || r.line.size() < 2) continue; // highways only
        pack::NetworkRoad base;
        base.osmId = r.osmId;
        base.roadClass = std::uint8_t(std::clamp<int>(r.weight, 0, 5));
        base.flags = r.oneway > 0   ? pack::kRoadFlagOnewayForward
                     : r.oneway < 0 ? pack::kRoadFlagOnewayBackward
                                    : 0;
        if (r.roundabout) base.flags |= pack::kRoadFlagRoundabout;
        if (auto it = loas.find(r.osmId); it != loas.end())
            base.firstLoa = std::uint8_t(it->second.first),
            base.lastLoa = std::uint8_t(it->second.second);
        base.name = r.name.substr(0, pack::kMaxRoadText);
        base.ref = r.ref.substr(0, pack::kMaxRoadText);
        // The runs of the way inside the extent, each a road of its own; a node only for the
        // runs kept (the pack numbers nodes in the order roads first name them).
        std::vector<Key> keys;
        auto flush = [&] {
            if (keys.size() >= 2) {
                pack::NetworkRoad run = base;
                for (const Key &k : keys)
                    run.nodes.push_back(node(k));
                net.roads.push_back(std::move(run));
            }
            keys.clear();
        };
        const auto keyOf = [](glm::dvec2 p) {
            return Key{std::llround(p.x / kNodeKeyM), std::llround(p.y / kNodeKeyM)};
        };
        std::optional<Key> before; // the node before, beyond the extent
        for (const glm::dvec2 &p : r.line) {
            if (!inside(data.boundsM, p)) {
                if (crossings && !keys.empty()) keys.push_back(keyOf(p)); // across the cut
                flush();
                before = keyOf(p);
                continue;
            }
            if (crossings && keys.empty() && before) keys.push_back(*before);
            before.reset();
            const Key k = keyOf(p);
            if (keys.empty() || keys.back() != k) keys.push_back(k);
        }
        flush();
    }
    contractCoincident(net);
    if (terrain)
        for (const auto &p : net.nodesM)
            net.nodeHeightsM.push_back(float(terrain->sample(p[0], p[1])));
    return net;
}

} // namespace loamap::prep
