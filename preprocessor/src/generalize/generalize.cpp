// SPDX-License-Identifier: MIT
// LOAs (thesis 3.6–3.8): cells per road-weight threshold, buildings mapped bottom-up with
// aggregated statistics N = sum h a, D = sum a, and the sparse-cell rule.
#include "generalize/generalize.h"

#include "cells/cells.h"
#include "cells/windows.h"
#include "features/pieces.h"
#include "generalize/loascale.h"
#include "geom/clip.h"
#include "landmarks/landmarks.h"
#include "model/model.h"
#include "split/RecordHolder.h"
#include "split/Split.h"

#include <loamap/Parallel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>

namespace loamap::prep {

namespace {

std::vector<int> weightThresholds(const SourceData &data) {
    std::set<int> w;
    for (const Road &r : data.roads)
        if (r.weight >= 1) w.insert(r.weight);
    if (!data.barriers.empty()) w.insert(1); // road surfaces bound the finest cells
    std::vector<int> out(w.begin(), w.end());
    out.push_back(kMaxWeight + 1); // the whole area
    return out;
}

// Each ring simplified to `tol`; an outline that would collapse is kept as it is (a small
// child must not vanish from its parent's closing), a collapsing hole is dropped.
std::vector<Polygon> simplifiedOrKept(const std::vector<Polygon> &shapes, double tol) {
    std::vector<Polygon> out;
    out.reserve(shapes.size());
    for (const Polygon &p : shapes) {
        Polygon q;
        q.outer = simplifyRing(p.outer, tol);
        if (q.outer.size() < 3 ||
            std::abs(signedArea(q.outer)) < 0.5 * std::abs(signedArea(p.outer)))
            q.outer = p.outer;
        for (const Ring &h : p.holes) {
            Ring sh = simplifyRing(h, tol);
            if (sh.size() >= 3) q.holes.push_back(std::move(sh));
        }
        out.push_back(std::move(q));
    }
    return out;
}

// The box of `shapes` (x0, y0, x1, y1); inverted when there are none.
std::array<double, 4> unionBox(const std::vector<Polygon> &shapes) {
    std::array<double, 4> box{1e300, 1e300, -1e300, -1e300};
    for (const Polygon &p : shapes) {
        const auto b = bounds(p);
        box = {std::min(box[0], b[0]), std::min(box[1], b[1]), std::max(box[2], b[2]),
               std::max(box[3], b[3])};
    }
    return box;
}

// With --bbox the cells the cut splits were made whole, from their buildings on both sides
// (SourceData::cellBoundsM), as the whole input's pack makes them. A block belongs, as a
// building does, to the pack whose box holds its centre (the centre of its box; the box's true
// edges are the cut ring less its overlap, kCutOverlapM, its near axis-aligned sides moved in
// by that along x or y): the pack beside it makes the same cell and draws it, so the two draw
// it once, whole, with no wall along the cut. Here it stays a feature without geometry
// (Cell::elsewhere), which this pack's buildings generalize to. A cell that reaches where the
// reading stopped may be larger than either pack sees, and each pack's differs: each keeps its
// block's part within its box. The landmarks beyond the cut were found with the rest (their
// footprints are cut out of the blocks here too, and the hierarchy is the whole input's): the
// neighbouring pack draws them.
void keepWithinCut(Generalization &g, const SourceData &data,
                   const std::vector<std::vector<Polygon>> &cells) {
    if (data.cutRingM.size() != 4 || !(data.cellBoundsM[2] > data.cellBoundsM[0])) return;
    std::erase_if(g.landmarks, [](const LandmarkInfo &l) { return l.record.context; });
    const double m = kCutOverlapM;
    Polygon box;
    box.outer = {data.cutRingM[0] + glm::dvec2(m, m), data.cutRingM[1] + glm::dvec2(-m, m),
                 data.cutRingM[2] + glm::dvec2(-m, -m), data.cutRingM[3] + glm::dvec2(m, -m)};
    const auto &e = data.cellBoundsM;
    const auto cutShort = [&](const Polygon &cell) {
        const auto b = bounds(cell);
        const std::uint8_t cut = data.cellBoundsCut;
        return ((cut & 1) && b[0] <= e[0] + 1.0) || ((cut & 2) && b[1] <= e[1] + 1.0) ||
               ((cut & 4) && b[2] >= e[2] - 1.0) || ((cut & 8) && b[3] >= e[3] - 1.0);
    };
    for (std::size_t k = 0; k < g.cellLoas.size(); ++k)
        for (std::size_t c = 0; c < g.cellLoas[k].cells.size(); ++c) {
            Cell &cell = g.cellLoas[k].cells[c];
            if (!cell.block) continue;
            const auto &b = cell.blockBoxM;
            const bool here = contains(box, {0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3])});
            if (k < cells.size() && c < cells[k].size() && cutShort(cells[k][c])) {
                cell.shape = clip::intersection(cell.shape, {box});
                if ((cell.block = !cell.shape.empty())) cell.blockBoxM = unionBounds(cell.shape);
            } else if (!here) {
                cell.elsewhere = true;
                cell.shape.clear();
            }
        }
}

} // namespace

Generalization generalize(const SourceData &data, const Settings &s,
                          const std::function<void(double)> &onProgress) {
    return generalize(data, s, Split::local(), onProgress);
}

Generalization generalize(const SourceData &data, const Settings &s, const Split &split,
                          const std::function<void(double)> &onProgress) {
    auto report = [&](double f) {
        if (onProgress) onProgress(f);
    };
    Generalization g;
    std::vector<int> thresholds = weightThresholds(data);

    const int threads = resolveThreads(s.threads);

    // Cells of each LOA are independent: computed together (cells/windows.h).
    std::vector<WindowStats> windows;
    const std::vector<std::vector<Polygon>> cells =
        thresholdCells(data, thresholds, s, split, threads, &g.warnings, &windows);
    report(0.3); // cells take about a third of this stage on the sample cities

    g.buildingCell = assignBuildingsToCells(data, cells[0], threads, split);
    // Each LOA's cells map to the coarser LOA's cell they overlap most (bottom-up), and each
    // building to its cell at every LOA: the LOA ranges come from these cells.
    std::vector<std::vector<std::optional<std::uint32_t>>> parentOf(thresholds.size());
    for (std::size_t k = 1; k < thresholds.size(); ++k)
        parentOf[k] = assignToCells(cells[k - 1], cells[k], threads, split);
    // What reads every building's record runs where they all are (split/RecordHolder.h), and
    // its results go to every process: the scale, the landmarks, each cell's statistics and a
    // sparse LOA1 cell's groups.
    if (holdsEveryRecord(split)) {
        std::vector<std::vector<std::optional<std::uint32_t>>> cellOf(thresholds.size());
        cellOf[0] = g.buildingCell;
        for (std::size_t k = 1; k < thresholds.size(); ++k) {
            cellOf[k].resize(data.buildings.size());
            for (std::size_t b = 0; b < data.buildings.size(); ++b)
                if (cellOf[k - 1][b]) cellOf[k][b] = parentOf[k][*cellOf[k - 1][b]];
        }
        g.scale = loaScaleFromData(data, cells, cellOf, s);
        g.landmarks = detectLandmarks(data, cells[0], g.buildingCell, s);
    }
    shareScaleAndLandmarks(g, data, split);
    // Only the LOAs a user can see are stored (the same count on every rank: from the shared
    // scale). A fixed table (--loa-ranges, no buildings) and --all-loas keep them all.
    if (s.loaEdgesM.empty() && !s.allLoas) {
        const std::size_t keep = reachableLoaCount(g.scale, data.boundsM);
        thresholds.resize(keep - 1);
        g.scale.edgesM.resize(keep);
        g.scale.typicalSizeM.resize(keep);
    }

    // The landmarks' footprints are cut out of the blocks on every rank, and their radii set
    // d_start: the owners of their shards compute them.
    std::vector<Polygon> landmarkFootprints(g.landmarks.size());
    {
        const ShardGrid shards = shardsOf(data, split);
        auto shapes = mapOwned<LandmarkShape>(
            split, g.landmarks.size(),
            [&](std::size_t i) { return shards.ownerOfPoint(g.landmarks[i].record.centroidM); }, 1,
            [&](std::size_t i) {
                const Building &b = buildingAt(data, split, g.landmarks[i].building);
                return LandmarkShape{b.footprint(), landmarkRadiusM(b), b.name()};
            });
        for (std::size_t i = 0; i < shapes.size(); ++i) {
            g.landmarks[i].radiusM = shapes[i].radiusM;
            g.landmarks[i].name = std::move(shapes[i].name);
            landmarkFootprints[i] = std::move(shapes[i].footprint);
        }
    }
    std::string hierarchyWarning;
    buildLandmarkHierarchy(g.landmarks, s, &hierarchyWarning);
    if (!hierarchyWarning.empty()) g.warnings.push_back(std::move(hierarchyWarning));
    for (LandmarkInfo &l : g.landmarks)
        l.lastLoa = landmarkLastLoa(l, g.scale);

    // Members per cell, LOA1 from the buildings, higher LOAs through the parent relation
    // (where every record is; elsewhere the lists stay empty).
    std::vector<std::vector<std::vector<std::uint32_t>>> members(thresholds.size());
    std::vector<std::vector<std::vector<std::uint32_t>>> children(thresholds.size());
    members[0].resize(cells[0].size());
    if (holdsEveryRecord(split))
        for (std::uint32_t i = 0; i < data.buildings.size(); ++i)
            if (g.buildingCell[i] && g.landmarkOf(i) < 0)
                members[0][*g.buildingCell[i]].push_back(i);

    g.cellLoas.resize(thresholds.size());
    for (std::size_t k = 0; k < thresholds.size(); ++k) {
        LoaLevel &loa = g.cellLoas[k];
        loa.minWeight = thresholds[k];
        for (std::uint32_t c : windows[k].computedPerRound)
            loa.cellWindows += c;
        loa.cells.resize(cells[k].size());
        if (k > 0) {
            // Bottom-up: children of LOA k-1 map to the LOA k cell they overlap most.
            members[k].resize(cells[k].size());
            children[k].resize(cells[k].size());
            for (std::size_t c = 0; c < parentOf[k].size(); ++c) {
                if (!parentOf[k][c]) continue;
                children[k][*parentOf[k][c]].push_back(static_cast<std::uint32_t>(c));
                g.cellLoas[k - 1].cells[c].parent = *parentOf[k][c];
                auto &dst = members[k][*parentOf[k][c]];
                dst.insert(dst.end(), members[k - 1][c].begin(), members[k - 1][c].end());
            }
            // Each LOA's members are every building again (4 bytes each): one LOA's at a time.
            std::vector<std::vector<std::uint32_t>>().swap(members[k - 1]);
            std::vector<std::optional<std::uint32_t>>().swap(parentOf[k]);
        }
        // Landmarks shown at this LOA (thesis: level i goes with LOA i+1; here every LOA up to
        // the landmark's d_end) are cut out of the blocks with a small buffer.
        std::vector<Polygon> cutouts;
        for (std::size_t i = 0; i < g.landmarks.size(); ++i)
            if (g.landmarks[i].lastLoa >= k + 1) cutouts.push_back(landmarkFootprints[i]);
        cutouts = clip::offset(cutouts, s.landmarkBufferM);
        std::vector<std::array<double, 4>> cutoutBounds;
        for (const Polygon &p : cutouts)
            cutoutBounds.push_back(bounds(p));

        // Every cell's statistics (summed where every record is), then its block. A dense cell's
        // block is the cell. Beyond the thesis, a sparse cell's is the closing of its buildings
        // (bridging gaps up to 2r, r growing with the LOA), clipped to the cell. LOA1 closes the
        // footprints; higher LOAs close their children's blocks, which already hold the smaller
        // closings: far fewer polygons, same result up to the children's cell boundaries. The
        // children are first simplified to half this LOA's pixel (the block is simplified to one
        // pixel afterwards): their finer vertices only multiply the intersections of the offsets.
        const double tol = toleranceOf(g.scale, k + 1, s);
        const double r = s.closingRadiusM * double(k + 1);
        // The parts to shape: a dense cell is one, a sparse cell one per group of the shapes it
        // closes whose closings cannot meet (clip::closingGroups). Clipper's offsets cost
        // superlinearly in the polygons of one call, so the groups are cheaper in total, and
        // they are what a sparse cell of thousands of footprints needs to be shared out.
        struct Part {
            std::size_t cell;
            bool whole = false;                   ///< a dense cell: the block is the cell
            std::vector<const Polygon *> closes;  ///< what to close (LOA1: where made)
            std::vector<std::uint32_t> buildings; ///< LOA1: the footprints closed
        };
        std::vector<Part> parts;
        std::vector<double> cost; // the parts are dealt costliest first
        for (std::size_t c = 0; c < cells[k].size(); ++c)
            loa.cells[c].cellAreaM2 = area(cells[k][c]);
        for (std::size_t c = 0; c < cells[k].size(); ++c) { // in member order (bytes)
            Cell &cell = loa.cells[c];
            for (std::uint32_t bi : members[k][c]) {
                const Building &b = data.buildings[bi];
                cell.sumHA += b.heightM * b.areaM2;
                cell.sumA += b.areaM2;
                cell.sumH2A += b.heightM * b.heightM * b.areaM2;
            }
        }
        shareCellStatistics(loa, split);
        // LOA1's sparse cells group their footprints by their boxes, which the record holder
        // plans, and the others get what mapShared deals by. Coarser LOAs group their
        // children's blocks, which every process holds.
        const bool planned = k == 0;
        for (std::size_t c = 0; c < cells[k].size() && (!planned || holdsEveryRecord(split)); ++c) {
            const Cell &cell = loa.cells[c];
            if (cell.sumA <= 0.0) continue; // nothing built: no block (never filled)
            if (cell.sumA / cell.cellAreaM2 >= s.builtUpThreshold) {
                parts.push_back({c, true, {}, {}});
                cost.push_back(double(cells[k][c].outer.size()));
                continue;
            }
            // What it closes and their boxes (before simplification: they hold the simplified
            // rings, so the groups can only be coarser than needed, never too fine) and sizes.
            // LOA1 closes footprints, which a rank of a split may not hold: their summaries.
            std::vector<const Polygon *> shapes;
            std::vector<std::array<double, 4>> boxes;
            std::vector<double> vertices;
            if (k == 0)
                for (std::uint32_t bi : members[0][c]) {
                    const auto b = footprintBox(data.buildings[bi]);
                    boxes.push_back({b[0], b[1], b[2], b[3]});
                    vertices.push_back(double(footprintVertices(data.buildings[bi])));
                }
            else
                for (std::uint32_t child : children[k][c])
                    for (const Polygon &p : g.cellLoas[k - 1].cells[child].shape) {
                        shapes.push_back(&p);
                        boxes.push_back(bounds(p));
                        vertices.push_back(double(p.outer.size()));
                    }
            for (const std::vector<std::size_t> &group : clip::closingGroups(boxes, r)) {
                Part part{c, false, {}, {}};
                double closed = 0.0;
                for (const std::size_t i : group) {
                    if (k == 0)
                        part.buildings.push_back(members[0][c][i]);
                    else
                        part.closes.push_back(shapes[i]);
                    closed += vertices[i];
                }
                parts.push_back(std::move(part));
                cost.push_back(closed * std::log2(2.0 + closed)); // offsets sweep: n log n
            }
        }
        if (planned) {
            std::vector<PartHead> heads;
            for (std::size_t j = 0; j < parts.size(); ++j)
                heads.push_back({parts[j].cell, std::uint64_t(parts[j].whole), cost[j]});
            heads = partsFromRecordHolder(std::move(heads), cells[k].size(), split);
            for (std::size_t j = parts.size(); j < heads.size(); ++j) { // planned elsewhere
                parts.push_back({std::size_t(heads[j].cell), heads[j].whole != 0, {}, {}});
                cost.push_back(heads[j].cost);
            }
        }
        for (Cell &cell : loa.cells)
            cell.sparse = cell.sumA > 0.0 && cell.sumA / cell.cellAreaM2 < s.builtUpThreshold;
        // LOA1: the footprints each part closes, where it is made (lent where not held).
        PartFootprints footprints;
        if (k == 0) {
            std::vector<std::vector<std::uint32_t>> closes(parts.size());
            for (std::size_t j = 0; j < parts.size(); ++j)
                closes[j] = std::move(parts[j].buildings);
            footprints = footprintsOfParts(data, std::move(closes), cost, split);
            for (std::size_t j = 0; j < parts.size(); ++j)
                for (std::uint32_t bi : footprints.closes[j])
                    parts[j].closes.push_back(&footprints.footprint(data, split, bi));
        }
        const auto shapePart = [&](std::size_t j) {
            const Part &part = parts[j];
            std::vector<Polygon> shape = {cells[k][part.cell]};
            if (!part.whole) {
                std::vector<Polygon> closes;
                for (const Polygon *p : part.closes)
                    closes.push_back(*p);
                if (k > 0) closes = simplifiedOrKept(closes, 0.5 * tol);
                const std::vector<Polygon> closed = clip::closing(closes, r);
                // The cell only near this group (a metre beyond it): a coarse cell carries
                // thousands of vertices, and each group would pay for all of them.
                auto box = unionBox(closed);
                box = {box[0] - 1.0, box[1] - 1.0, box[2] + 1.0, box[3] + 1.0};
                const Polygon near = clip::cutToBox(cells[k][part.cell], box);
                shape = near.outer.empty() ? std::vector<Polygon>{}
                                           : clip::intersection(closed, {near});
            }
            // Only the cutouts that reach this block: each part would otherwise pay for every
            // landmark of the city (O(parts x landmarks)).
            std::vector<Polygon> near;
            const std::array<double, 4> box = unionBox(shape);
            for (std::size_t i = 0; i < cutouts.size(); ++i) {
                const auto &b = cutoutBounds[i];
                if (boxesMeet(b, box)) near.push_back(cutouts[i]);
            }
            if (!near.empty()) shape = clip::difference(shape, near);
            return PartShape{std::move(shape)};
        };
        auto shaped = mapShared<PartShape>(split, cost, threads, shapePart);
        // A cell's block: its parts' blocks in part order (disjoint: no union needed).
        for (std::size_t j = 0; j < parts.size(); ++j)
            for (Polygon &p : shaped[j].shape)
                loa.cells[parts[j].cell].shape.push_back(std::move(p));
        for (Cell &cell : loa.cells)
            if ((cell.block = !cell.shape.empty())) cell.blockBoxM = unionBounds(cell.shape);
        double vBuildings = 0.0, vBefore = 0.0, vAfter = 0.0;
        for (const Cell &cell : loa.cells) {
            if (cell.sumA <= 0.0) continue;
            double shapeArea = 0.0;
            for (const Polygon &p : cell.shape)
                shapeArea += area(p);
            vBuildings += cell.sumHA;
            vBefore += cell.mean() * cell.cellAreaM2;
            vAfter += cell.mean() * shapeArea;
        }
        report(0.3 + 0.7 * double(k + 1) / double(thresholds.size()));
        if (vBuildings > 0) {
            loa.volumeErrorBefore = std::abs(vBefore - vBuildings) / vBuildings;
            loa.volumeErrorAfter = std::abs(vAfter - vBuildings) / vBuildings;
        }
    }
    keepWithinCut(g, data, cells);
    return g;
}

} // namespace loamap::prep
