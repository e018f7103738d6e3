// SPDX-License-Identifier: MIT
// What a process of a split holds of the input: beside the SourceData it thins, on the Split
// (Split::holding), set by keepOwnShards and keepOwnLinework (split/Split.h). One process holds
// everything: its Holding stays empty, and every function here answers as for whole data. The
// stages ask through these functions, so they read the same on one process and on a split.
#pragma once

#include "model/model.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

namespace loamap::prep {

class ShardGrid;
class Split;

struct Holding {
    /** Set where SourceData::buildings holds a part: each held building's index among all
     *  (ascending), how many there are, and the source they all share (-1: mixed). */
    struct Buildings {
        std::vector<std::uint32_t> indices;
        std::size_t total = 0;
        int commonSource = -1;
    };
    std::optional<Buildings> buildings;
    /** The shards, fixed from every building, so that a process holding a part places them
     *  alike (shardsOf). */
    std::shared_ptr<const ShardGrid> shards;
    /** Set on every rank where ranks other than 0 keep only some lines: what every rank keeps
     *  (the others travel: lendLines). */
    struct LinesKept {
        int fromWeight = kMaxWeight + 1; ///< the roads of at least this weight, and coastlines
        bool areas = false;              ///< every area
    };
    std::optional<LinesKept> linesKept;
    /** The roads and areas whose geometry (and name) this process dropped, by index: what it
     *  still knows of them. */
    std::unordered_map<std::uint32_t, LineSummary> roadsAway, areasAway;
};

/** The Holding of the process `split` runs on. */
const Holding &holdingOf(const Split &split);
/** Whether the ranks hold parts of the lines (keepOwnLinework): a map over lines must bring
 *  its items' lines to the ranks that compute them (lendLines). */
bool linesTravel(const Split &split);

/** The shards of this split (fixed by keepOwnShards where it ran, else made from `data`): who
 *  owns the item at a point (mapOwned). */
ShardGrid shardsOf(const SourceData &data, const Split &split);

/** How many buildings there are in all (SourceData::buildings may hold a part). */
std::size_t buildingCount(const SourceData &data, const Split &split);
/** The place in SourceData::buildings of building `index`; none where it is not held here. */
std::optional<std::size_t> slotOf(const SourceData &data, const Split &split, std::size_t index);
/** Building `index`; throws std::out_of_range where it is not held here. */
const Building &buildingAt(const SourceData &data, const Split &split, std::size_t index);
/** The index among all of the building in place `slot`. */
std::size_t indexOf(const Split &split, std::size_t slot);
/** The same, for a Holding kept beyond its Split's life (tests, reports). */
std::size_t buildingCount(const SourceData &data, const Holding &holding);
std::optional<std::size_t> slotOf(const SourceData &data, const Holding &holding,
                                  std::size_t index);
std::size_t indexOf(const Holding &holding, std::size_t slot);

/** Whether this process holds road (area) `i`'s geometry. */
bool roadHeld(const Split &split, std::size_t i);
bool areaHeld(const Split &split, std::size_t i);
/** Road (area) `i`'s summary: made from its geometry where held, else what was kept of it. */
LineSummary roadSummary(const SourceData &data, const Split &split, std::size_t i);
LineSummary areaSummary(const SourceData &data, const Split &split, std::size_t i);

} // namespace loamap::prep
