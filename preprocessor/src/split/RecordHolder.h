// SPDX-License-Identifier: MIT
// What the process holding every building's record computes for the others. One process holds
// them all; on a split, rank 0 keeps every record (keepOwnShards) and the other ranks only their
// own buildings. generalize() computes the cell statistics, the LOA scale, the landmarks and the
// groups of LOA1's sparse cells where the records are, and these functions bring the results to
// every process: on one process each is a no-op, so both paths run the same lines.
#pragma once

#include "model/model.h"
#include "split/Split.h"
#include "split/Wire.h"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace loamap::prep {

/** Whether this process holds every building's record: one process, or rank 0 of a split. */
bool holdsEveryRecord(const Split &split);

/** The record holder's `values` on every process (the others pass none); `what` names them in
 *  the error when they do not arrive whole. Collective. */
template <typename T>
std::vector<T> fromRecordHolder(std::vector<T> values, const Split &split, const char *what) {
    if (split.size() <= 1) return values;
    const auto bytes = fromRank0(split, [&](wire::Writer &w) { w.pods(values); });
    wire::Reader rd(bytes);
    if (!rd.pods(values) || !rd.done())
        throw std::runtime_error(std::string("rank 0 sent ") + what + " that do not decode");
    return values;
}

/** Each cell's sums (N, D and the sum of h^2 a), from the record holder to every process.
 *  Collective. */
void shareCellStatistics(LoaLevel &loa, const Split &split);

/** The LOA scale and the landmarks (with their records), from the record holder to every
 *  process; checked against `data` (each landmark a building, in building order). Collective. */
void shareScaleAndLandmarks(Generalization &g, const SourceData &data, const Split &split);

/** A landmark's footprint, radius and name, from the process that holds it to every one. */
struct LandmarkShape {
    Polygon footprint;
    double radiusM = 0.0;
    std::string name;
};
void write(wire::Writer &w, const LandmarkShape &l);
bool read(wire::Reader &r, LandmarkShape &l);

/** A block (or the part of one) as it travels from the process that shaped it. */
struct PartShape {
    std::vector<Polygon> shape;
};
void write(wire::Writer &w, const PartShape &p);
bool read(wire::Reader &r, PartShape &p);

/** A part of a cell (a dense cell, or a group of a sparse cell's buildings) as the record
 *  holder plans it: what mapShared deals the parts by. */
struct PartHead {
    std::uint64_t cell = 0;
    std::uint64_t whole = 0; ///< 1: a dense cell (no padding: the bytes travel as they are)
    double cost = 0.0;
};

/** The record holder's parts on every process: `heads` as planned there (the others pass
 *  none), each checked to name one of `cells` cells. Collective. */
std::vector<PartHead> partsFromRecordHolder(std::vector<PartHead> heads, std::size_t cells,
                                            const Split &split);

/** The footprints the parts of LOA1's sparse cells close, where the parts are made. */
struct PartFootprints {
    /** Per part, the buildings it closes where this process makes it (elsewhere none). */
    std::vector<std::vector<std::uint32_t>> closes;
    /** Building `index`'s footprint: held here, or lent for the parts made here. */
    const Polygon &footprint(const SourceData &data, const Split &split, std::uint32_t index) const;

    std::unordered_map<std::uint32_t, Polygon> lent;
};

/** Part j closes the footprints of the buildings `closes[j]` (known where the records are) and
 *  is dealt by `costs` as mapShared deals it: the processes that make a part get the
 *  footprints they do not hold from those that do (lendFootprints). Collective. */
PartFootprints footprintsOfParts(const SourceData &data,
                                 std::vector<std::vector<std::uint32_t>> closes,
                                 const std::vector<double> &costs, const Split &split);

} // namespace loamap::prep
