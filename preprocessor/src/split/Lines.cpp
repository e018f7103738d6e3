// SPDX-License-Identifier: MIT
// Line sharding: which roads and areas a rank of a split holds, and the lines lent
// to the groups whose cell windows reach them (split/Split.h).
#include "cells/windows.h"
#include "split/Split.h"

#include <loamap/Check.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace loamap::prep {

namespace {

// How many lines this rank holds, and their vertices and those of all lines, for the report.
struct Count {
    std::size_t held = 0, vertices = 0, heldVertices = 0;
};
Count heldLines(const SourceData &data, const Split &split) {
    Count c;
    for (std::size_t i = 0; i < data.roads.size(); ++i) {
        const std::size_t v = roadSummary(data, split, i).vertices;
        const bool held = roadHeld(split, i);
        c.held += held ? 1 : 0, c.vertices += v, c.heldVertices += held ? v : 0;
    }
    for (std::size_t i = 0; i < data.areas.size(); ++i) {
        const LineSummary sum = areaSummary(data, split, i);
        const std::size_t v = std::size_t(sum.vertices) + sum.holeVertices;
        const bool held = areaHeld(split, i);
        c.held += held ? 1 : 0, c.vertices += v, c.heldVertices += held ? v : 0;
    }
    return c;
}

std::size_t report(const SourceData &data, const Split &split) {
    const Count c = heldLines(data, split);
    if (split.size() > 1)
        split.setHeldLines(data.roads.size() + data.areas.size(), c.held, c.vertices,
                           c.heldVertices);
    return c.held;
}

bool keptEverywhere(const Holding::LinesKept &kept, const Road &r) {
    return r.styleClass == kCoastlineStyle || r.weight >= kept.fromWeight;
}

void dropLine(Road &r, std::size_t i, const LineSummary &summary, Holding &holding) {
    holding.roadsAway.emplace(std::uint32_t(i), summary);
    std::vector<glm::dvec2>().swap(r.line);
    std::string().swap(r.name);
    std::string().swap(r.ref);
}

void dropLine(Area &a, std::size_t i, const LineSummary &summary, Holding &holding) {
    holding.areasAway.emplace(std::uint32_t(i), summary);
    a.polygon = Polygon{};
    std::string().swap(a.name);
}

// The sorted, unique copy of `list`, checked against `size`.
std::vector<std::uint32_t> sortedIndices(std::vector<std::uint32_t> list, std::size_t size,
                                         const char *what) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    LOAMAP_CHECK(list.empty() || list.back() < size, what);
    return list;
}

} // namespace

std::size_t keepOwnLinework(SourceData &data, const Settings &s, const Split &split) {
    Holding &holding = split.holding();
    if (split.size() <= 1 || holding.linesKept || !s.splitLines) return report(data, split);
    // What every rank keeps: the linework of the thresholds over the whole extent. A threshold
    // holds fewer lines the higher its weight, so those are the roads of the lowest weight
    // whose linework is one window, and up, with every area (in every threshold's linework).
    Holding::LinesKept kept;
    for (int w = 1; w <= kMaxWeight; ++w)
        if (cellWindowLevel(data, w, s, split) == 0) {
            kept.fromWeight = w, kept.areas = true;
            break;
        }
    holding.linesKept = kept;
    const int me = split.rank();
    if (me == 0) return report(data, split); // it writes the road network, the labels
    const ShardGrid shards = shardsOf(data, split);
    for (std::size_t i = 0; i < data.roads.size(); ++i) {
        Road &r = data.roads[i];
        if (keptEverywhere(kept, r)) continue;
        const LineSummary sum = summaryOf(r);
        if (shards.ownerOfPoint(sum.pointM) != me) dropLine(r, i, sum, holding);
    }
    if (!kept.areas) {
        std::vector<LineSummary> sums(data.areas.size());
        std::vector<std::uint8_t> own(data.areas.size(), 0);
        std::vector<std::array<double, 4>> woods; // this rank's: water is cut out of them
        for (std::size_t i = 0; i < data.areas.size(); ++i) {
            sums[i] = summaryOf(data.areas[i]);
            own[i] = shards.ownerOfPoint(sums[i].pointM) == me;
            if (own[i] && data.areas[i].cls == AreaClass::Wood) woods.push_back(sums[i].boxM);
        }
        const CellWindows grid(data.boundsM, 6);
        const BoxIndex woodBoxes(std::move(woods), grid);
        for (std::size_t i = 0; i < data.areas.size(); ++i) {
            Area &a = data.areas[i];
            if (own[i] || (a.cls == AreaClass::Water && !woodBoxes.meeting(sums[i].boxM).empty()))
                continue;
            dropLine(a, i, sums[i], holding);
        }
    }
    return report(data, split);
}

LentLines lendLines(const SourceData &data, const std::vector<std::vector<std::uint32_t>> &roadsOf,
                    const std::vector<std::vector<std::uint32_t>> &areasOf, const Split &split) {
    LentLines out;
    const Holding &holding = holdingOf(split);
    if (split.size() <= 1 || !holding.linesKept) return out;
    const Holding::LinesKept &kept = *holding.linesKept;
    const ShardGrid shards = shardsOf(data, split);
    const int me = split.rank(), groups = split.groups();
    LOAMAP_CHECK(int(roadsOf.size()) == groups && int(areasOf.size()) == groups,
                 "lendLines: one list of roads and of areas per group");
    std::vector<std::vector<int>> ranksOf(static_cast<std::size_t>(groups));
    for (int r = 0; r < split.size(); ++r)
        ranksOf[std::size_t(split.groupOf(r))].push_back(r);
    // The owners send: each line to every other rank of each group that needs it.
    std::vector<wire::Writer> roadsTo(std::size_t(split.size())), areasTo(roadsTo.size());
    for (int g = 0; g < groups; ++g) {
        for (const std::uint32_t ri : sortedIndices(roadsOf[std::size_t(g)], data.roads.size(),
                                                    "lendLines: road index out of range")) {
            const Road &r = data.roads[ri];
            if (!roadHeld(split, ri) || keptEverywhere(kept, r) ||
                shards.ownerOfPoint(summaryOf(r).pointM) != me)
                continue;
            for (const int to : ranksOf[std::size_t(g)])
                if (to != me)
                    roadsTo[std::size_t(to)].pod(ri), roadsTo[std::size_t(to)].pods(r.line);
        }
        if (kept.areas) continue;
        for (const std::uint32_t ai : sortedIndices(areasOf[std::size_t(g)], data.areas.size(),
                                                    "lendLines: area index out of range")) {
            const Area &a = data.areas[ai];
            if (!areaHeld(split, ai) || shards.ownerOfPoint(summaryOf(a).pointM) != me) continue;
            for (const int to : ranksOf[std::size_t(g)])
                if (to != me)
                    areasTo[std::size_t(to)].pod(ai),
                        wire::write(areasTo[std::size_t(to)], a.polygon);
        }
    }
    std::vector<std::vector<std::uint8_t>> bytes(roadsTo.size());
    for (std::size_t r = 0; r < bytes.size(); ++r) {
        wire::Writer w;
        w.pods(roadsTo[r].bytes()), w.pods(areasTo[r].bytes());
        bytes[r] = std::move(w.bytes());
    }
    const std::size_t mine = std::size_t(split.groupOf(me));
    const std::vector<std::uint32_t> wantRoads =
        sortedIndices(roadsOf[mine], data.roads.size(), "lendLines: road index out of range");
    const std::vector<std::uint32_t> wantAreas =
        sortedIndices(areasOf[mine], data.areas.size(), "lendLines: area index out of range");
    const auto got = split.allToAll(std::move(bytes));
    for (std::size_t from = 0; from < got.size(); ++from) {
        const auto bad = [&]() {
            return std::runtime_error("rank " + std::to_string(from) +
                                      " sent lines that do not decode");
        };
        wire::Reader rd(got[from]);
        std::vector<std::uint8_t> roadBytes, areaBytes;
        if (!rd.pods(roadBytes) || !rd.pods(areaBytes) || !rd.done()) throw bad();
        // Each line once, from its owner, one this rank's group needs; kept where not held.
        const auto expected = [&](const std::vector<std::uint32_t> &want, std::uint32_t i,
                                  glm::dvec2 point) {
            return std::binary_search(want.begin(), want.end(), i) &&
                   shards.ownerOfPoint(point) == int(from);
        };
        for (wire::Reader rr(roadBytes); !rr.done();) {
            std::uint32_t ri = 0;
            std::vector<glm::dvec2> line;
            if (!rr.pod(ri) || !rr.pods(line) || ri >= data.roads.size() ||
                !expected(wantRoads, ri, roadSummary(data, split, ri).pointM) ||
                out.roads.count(ri))
                throw bad();
            if (!roadHeld(split, ri)) out.roads.emplace(ri, std::move(line));
        }
        for (wire::Reader ra(areaBytes); !ra.done();) {
            std::uint32_t ai = 0;
            Polygon polygon;
            if (!ra.pod(ai) || !wire::read(ra, polygon) || ai >= data.areas.size() ||
                !expected(wantAreas, ai, areaSummary(data, split, ai).pointM) ||
                out.areas.count(ai))
                throw bad();
            if (!areaHeld(split, ai)) out.areas.emplace(ai, std::move(polygon));
        }
    }
    for (const std::uint32_t ri : wantRoads)
        if (!roadHeld(split, ri) && !out.roads.count(ri))
            throw std::runtime_error("the line of road " + std::to_string(ri) +
                                     " did not arrive from the rank owning its shard");
    for (const std::uint32_t ai : wantAreas)
        if (!areaHeld(split, ai) && !out.areas.count(ai))
            throw std::runtime_error("the outline of area " + std::to_string(ai) +
                                     " did not arrive from the rank owning its shard");
    split.addLentLines(out.roads.size() + out.areas.size());
    return out;
}

} // namespace loamap::prep
