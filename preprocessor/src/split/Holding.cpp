// SPDX-License-Identifier: MIT
#include "split/Holding.h"

#include "split/Split.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace loamap::prep {

const Holding &holdingOf(const Split &split) { return split.holding(); }

bool linesTravel(const Split &split) {
    return split.size() > 1 && holdingOf(split).linesKept.has_value();
}

ShardGrid shardsOf(const SourceData &data, const Split &split) {
    const auto &fixed = holdingOf(split).shards;
    return fixed ? *fixed : ShardGrid(data, split.size());
}

std::size_t buildingCount(const SourceData &data, const Holding &holding) {
    return holding.buildings ? holding.buildings->total : data.buildings.size();
}

std::optional<std::size_t> slotOf(const SourceData &data, const Holding &holding,
                                  std::size_t index) {
    if (!holding.buildings)
        return index < data.buildings.size() ? std::optional<std::size_t>(index) : std::nullopt;
    const auto &ids = holding.buildings->indices;
    const auto it = std::lower_bound(ids.begin(), ids.end(), index);
    if (it == ids.end() || *it != index) return std::nullopt;
    return std::size_t(it - ids.begin());
}

std::size_t indexOf(const Holding &holding, std::size_t slot) {
    return holding.buildings ? holding.buildings->indices[slot] : slot;
}

std::size_t buildingCount(const SourceData &data, const Split &split) {
    return buildingCount(data, holdingOf(split));
}

std::optional<std::size_t> slotOf(const SourceData &data, const Split &split, std::size_t index) {
    return slotOf(data, holdingOf(split), index);
}

const Building &buildingAt(const SourceData &data, const Split &split, std::size_t index) {
    const auto slot = slotOf(data, split, index);
    if (!slot)
        throw std::out_of_range("building " + std::to_string(index) + " is not held by this rank");
    return data.buildings[*slot];
}

std::size_t indexOf(const Split &split, std::size_t slot) {
    return indexOf(holdingOf(split), slot);
}

bool roadHeld(const Split &split, std::size_t i) {
    return !holdingOf(split).roadsAway.count(std::uint32_t(i));
}

bool areaHeld(const Split &split, std::size_t i) {
    return !holdingOf(split).areasAway.count(std::uint32_t(i));
}

LineSummary roadSummary(const SourceData &data, const Split &split, std::size_t i) {
    const auto &away = holdingOf(split).roadsAway;
    if (auto it = away.find(std::uint32_t(i)); it != away.end()) return it->second;
    return summaryOf(data.roads[i]);
}

LineSummary areaSummary(const SourceData &data, const Split &split, std::size_t i) {
    const auto &away = holdingOf(split).areasAway;
    if (auto it = away.find(std::uint32_t(i)); it != away.end()) return it->second;
    return summaryOf(data.areas[i]);
}

} // namespace loamap::prep
