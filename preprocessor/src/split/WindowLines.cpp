// SPDX-License-Identifier: MIT
#include "split/WindowLines.h"

#include <algorithm>

namespace loamap::prep {

LentLines lendToWindows(const SourceData &data, std::vector<WindowLinework> &lw,
                        const std::vector<std::unique_ptr<CellWindows>> &grids, int round,
                        const std::vector<WindowJob> &jobs, const std::vector<double> &cost,
                        const Split &split) {
    if (!linesTravel(split)) return {};
    const std::vector<int> group = dealLargestFirst(cost, split.groups()); // as mapShared does
    std::vector<std::vector<std::uint32_t>> roadsOf(std::size_t(split.groups())),
        areasOf(roadsOf.size());
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        const WindowLinework &l = lw[jobs[j].k];
        const auto w = grids[jobs[j].k]->window(round, jobs[j].tile);
        // Every line the window reaches, held here or not: the lists are every rank's alike.
        for (const std::uint32_t i : l.roadBoxes.meeting(w))
            roadsOf[std::size_t(group[j])].push_back(l.roadIndex[i]);
        for (const std::uint32_t i : l.openBoxes.meeting(w))
            if (l.openIndex[i] < data.areas.size()) // not a barrier: every rank holds those
                areasOf[std::size_t(group[j])].push_back(l.openIndex[i]);
    }
    LentLines lent = lendLines(data, roadsOf, areasOf, split);
    for (WindowLinework &l : lw) {
        for (const auto &[ri, line] : lent.roads)
            if (auto at = std::lower_bound(l.roadIndex.begin(), l.roadIndex.end(), ri);
                at != l.roadIndex.end() && *at == ri)
                l.roads[std::size_t(at - l.roadIndex.begin())] = &line;
        for (const auto &[ai, polygon] : lent.areas)
            if (auto at = std::lower_bound(l.openIndex.begin(), l.openIndex.end(), ai);
                at != l.openIndex.end() && *at == ai)
                l.open[std::size_t(at - l.openIndex.begin())] = &polygon;
    }
    return lent;
}

void unlend(std::vector<WindowLinework> &lw, const SourceData &data, const Split &split) {
    for (WindowLinework &l : lw) {
        for (std::size_t i = 0; i < l.roads.size(); ++i)
            if (!roadHeld(split, l.roadIndex[i])) l.roads[i] = nullptr;
        for (std::size_t i = 0; i < l.open.size(); ++i)
            if (l.openIndex[i] < data.areas.size() && !areaHeld(split, l.openIndex[i]))
                l.open[i] = nullptr;
    }
}

SourceData lendThresholdLinework(const SourceData &data, int minWeight, int group,
                                 const Split &split) {
    std::vector<std::vector<std::uint32_t>> roadsOf(std::size_t(split.groups())),
        areasOf(roadsOf.size());
    for (std::size_t i = 0; i < data.roads.size(); ++i)
        if (data.roads[i].weight >= minWeight)
            roadsOf[std::size_t(group)].push_back(std::uint32_t(i));
    for (std::size_t i = 0; i < data.areas.size(); ++i)
        areasOf[std::size_t(group)].push_back(std::uint32_t(i));
    LentLines lent = lendLines(data, roadsOf, areasOf, split);
    SourceData whole;
    if (split.groupOf(split.rank()) != group) return whole;
    whole.boundsM = data.boundsM, whole.cellBoundsM = data.cellBoundsM;
    for (std::size_t i = 0; i < data.roads.size(); ++i) {
        const Road &r = data.roads[i];
        if (r.weight < minWeight) continue;
        Road copy;
        copy.weight = r.weight, copy.styleClass = r.styleClass;
        copy.line = roadHeld(split, i) ? r.line : std::move(lent.roads.at(std::uint32_t(i)));
        whole.roads.push_back(std::move(copy));
    }
    for (std::size_t i = 0; i < data.areas.size(); ++i) {
        Area copy;
        copy.polygon =
            areaHeld(split, i) ? data.areas[i].polygon : std::move(lent.areas.at(std::uint32_t(i)));
        whole.areas.push_back(std::move(copy));
    }
    if (minWeight <= 1) whole.barriers = data.barriers;
    return whole;
}

} // namespace loamap::prep
