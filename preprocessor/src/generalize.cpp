// SPDX-License-Identifier: MIT
// LOAs (thesis 3.6–3.8): cells per road-weight threshold, buildings mapped bottom-up with
// aggregated statistics N = sum h a, D = sum a, and the sparse-cell rule.
#include "abstraction.h"
#include "clip.h"
#include "model.h"
#include "split/Split.h"

#include <loamap/Parallel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

namespace loamap::prep {

namespace {

std::vector<int> weightThresholds(const SourceData &data) {
    std::set<int> w;
    for (const Road &r : data.roads)
        if (r.weight >= 1) w.insert(r.weight);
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

// The cells of one threshold, as they travel between ranks.
struct ThresholdCells {
    std::vector<Polygon> cells;
    std::string warning;
};
void write(wire::Writer &w, const ThresholdCells &t) {
    wire::write(w, t.cells);
    w.str(t.warning);
}
bool read(wire::Reader &r, ThresholdCells &t) { return wire::read(r, t.cells) && r.str(t.warning); }

// A shaped cell and its volumes (buildings, whole cell, shaped block), as they travel.
struct ShapedCell {
    Cell cell;
    std::array<double, 3> volumes{};
};
void write(wire::Writer &w, const ShapedCell &c) {
    wire::write(w, c.cell.shape);
    w.pod(c.cell.cellAreaM2), w.pod(c.cell.sumHA), w.pod(c.cell.sumA), w.pod(c.cell.sumH2A);
    w.pod(std::uint8_t(c.cell.sparse));
    w.pod(c.volumes);
}
bool read(wire::Reader &r, ShapedCell &c) {
    std::uint8_t sparse = 0;
    const bool ok = wire::read(r, c.cell.shape) && r.pod(c.cell.cellAreaM2) &&
                    r.pod(c.cell.sumHA) && r.pod(c.cell.sumA) && r.pod(c.cell.sumH2A) &&
                    r.pod(sparse) && r.pod(c.volumes);
    c.cell.sparse = sparse != 0;
    return ok;
}

// A threshold's cells cannot be split by shard (a coarse cell spans many), so each threshold
// is one job: dealt largest first to the least loaded rank, its cost estimated by the vertices
// of its linework. A pure function of the data and the rank count.
std::vector<int> thresholdOwners(const SourceData &data, const std::vector<int> &thresholds,
                                 int ranks) {
    std::vector<double> cost(thresholds.size(), 0.0);
    double areaVertices = 0.0;
    for (const Area &a : data.areas)
        areaVertices += double(a.polygon.outer.size());
    for (std::size_t k = 0; k < thresholds.size(); ++k) {
        if (thresholds[k] > kMaxWeight) continue; // the whole area: nothing to compute
        cost[k] = areaVertices;
        for (const Road &r : data.roads)
            if (r.weight >= thresholds[k]) cost[k] += double(r.line.size());
    }
    std::vector<std::size_t> order(thresholds.size());
    for (std::size_t k = 0; k < order.size(); ++k)
        order[k] = k;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
    std::vector<double> load(std::size_t(std::max(ranks, 1)), 0.0);
    std::vector<int> owner(thresholds.size(), 0);
    for (std::size_t k : order) {
        const auto least = std::min_element(load.begin(), load.end());
        owner[k] = int(least - load.begin());
        *least += cost[k];
    }
    return owner;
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
    const std::vector<int> thresholds = weightThresholds(data);

    const ShardGrid shards(data, split.size());
    const int threads = resolveThreads(s.threads);

    // Cells of each LOA are independent: compute them concurrently.
    const std::vector<int> owners = thresholdOwners(data, thresholds, split.size());
    std::vector<std::vector<Polygon>> cells(thresholds.size());
    {
        auto computed = mapOwned<ThresholdCells>(
            split, thresholds.size(), [&](std::size_t k) { return owners[k]; }, threads,
            [&](std::size_t k) {
                ThresholdCells t;
                t.cells = computeCells(data, thresholds[k], s, &t.warning);
                return t;
            });
        for (std::size_t k = 0; k < computed.size(); ++k) {
            cells[k] = std::move(computed[k].cells);
            if (!computed[k].warning.empty()) g.warnings.push_back(std::move(computed[k].warning));
        }
    }
    report(0.3); // cells take about a third of this stage on the sample cities

    std::vector<Polygon> footprints;
    for (const Building &b : data.buildings)
        footprints.push_back(b.footprint);
    g.buildingCell = assignToCells(footprints, cells[0], threads, split, shards);
    // Each LOA's cells map to the coarser LOA's cell they overlap most (bottom-up), and each
    // building to its cell at every LOA: the LOA ranges come from these cells.
    std::vector<std::vector<std::optional<std::uint32_t>>> parentOf(thresholds.size());
    std::vector<std::vector<std::optional<std::uint32_t>>> cellOf(thresholds.size());
    cellOf[0] = g.buildingCell;
    for (std::size_t k = 1; k < thresholds.size(); ++k) {
        parentOf[k] = assignToCells(cells[k - 1], cells[k], threads, split, shards);
        cellOf[k].resize(data.buildings.size());
        for (std::size_t b = 0; b < data.buildings.size(); ++b)
            if (cellOf[k - 1][b]) cellOf[k][b] = parentOf[k][*cellOf[k - 1][b]];
    }
    g.scale = loaScaleFromData(data, cells, cellOf, s);

    g.landmarks = detectLandmarks(data, cells[0], g.buildingCell, s);
    std::string hierarchyWarning;
    buildLandmarkHierarchy(data, g.landmarks, s, &hierarchyWarning);
    if (!hierarchyWarning.empty()) g.warnings.push_back(std::move(hierarchyWarning));
    for (LandmarkInfo &l : g.landmarks)
        l.lastLoa = landmarkLastLoa(l, g.scale);
    g.landmarkOf.assign(data.buildings.size(), -1);
    for (std::size_t i = 0; i < g.landmarks.size(); ++i)
        g.landmarkOf[g.landmarks[i].building] = std::int32_t(i);

    // Members per cell, LOA1 from the buildings, higher LOAs through the parent relation.
    std::vector<std::vector<std::vector<std::uint32_t>>> members(thresholds.size());
    std::vector<std::vector<std::vector<std::uint32_t>>> children(thresholds.size());
    members[0].resize(cells[0].size());
    for (std::uint32_t i = 0; i < data.buildings.size(); ++i)
        if (g.buildingCell[i] && g.landmarkOf[i] < 0) members[0][*g.buildingCell[i]].push_back(i);

    g.cellLoas.resize(thresholds.size());
    for (std::size_t k = 0; k < thresholds.size(); ++k) {
        LoaLevel &loa = g.cellLoas[k];
        loa.minWeight = thresholds[k];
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
        }
        // Landmarks shown at this LOA (thesis: level i goes with LOA i+1; here every LOA up to
        // the landmark's d_end) are cut out of the blocks with a small buffer.
        std::vector<Polygon> cutouts;
        for (const LandmarkInfo &l : g.landmarks)
            if (l.lastLoa >= k + 1) cutouts.push_back(data.buildings[l.building].footprint);
        cutouts = clip::offset(cutouts, s.landmarkBufferM);

        // Cells of one LOA are independent (they read only the finer LOA): shape them
        // concurrently, each into its own slot, and sum the volumes in cell order.
        const double tol = toleranceOf(g.scale, k + 1, s);
        // Each on the rank that owns its box centre, the shards balanced by what the cells cost:
        // the vertices of the cell and of what a sparse cell closes.
        std::vector<glm::dvec2> at(cells[k].size());
        std::vector<double> cost(cells[k].size());
        for (std::size_t c = 0; c < cells[k].size(); ++c) {
            at[c] = boxCentre(bounds(cells[k][c]));
            cost[c] = double(cells[k][c].outer.size());
            if (k == 0)
                for (std::uint32_t bi : members[0][c])
                    cost[c] += double(data.buildings[bi].footprint.outer.size());
            else
                for (std::uint32_t child : children[k][c])
                    for (const Polygon &p : g.cellLoas[k - 1].cells[child].shape)
                        cost[c] += double(p.outer.size());
        }
        const std::vector<int> owner = shards.balance(at, cost);
        auto shaped = mapOwned<ShapedCell>(
            split, cells[k].size(), [&](std::size_t c) { return owner[c]; }, threads,
            [&](std::size_t c) {
                ShapedCell out;
                Cell &cell = out.cell;
                cell.cellAreaM2 = area(cells[k][c]);
                for (std::uint32_t bi : members[k][c]) {
                    const Building &b = data.buildings[bi];
                    cell.sumHA += b.heightM * b.areaM2;
                    cell.sumA += b.areaM2;
                    cell.sumH2A += b.heightM * b.heightM * b.areaM2;
                }
                if (cell.sumA <= 0.0) return out; // nothing built: no block (never filled)
                std::vector<Polygon> shape = {cells[k][c]};
                if (cell.sumA / cell.cellAreaM2 < s.builtUpThreshold) {
                    // Beyond the thesis: a sparse cell becomes the closing of its buildings
                    // (bridging gaps up to 2r, r growing with the LOA), clipped to the cell.
                    cell.sparse = true;
                    const double r = s.closingRadiusM * double(k + 1);
                    // LOA1 closes the footprints; higher LOAs close their children's blocks,
                    // which already hold the smaller closings: far fewer polygons, same result
                    // up to the children's cell boundaries. The children are first simplified to
                    // half this LOA's pixel (the block is simplified to one pixel afterwards):
                    // their finer vertices only multiply the intersections of the offsets.
                    std::vector<Polygon> memberShapes;
                    if (k == 0) {
                        for (std::uint32_t bi : members[0][c])
                            memberShapes.push_back(data.buildings[bi].footprint);
                    } else {
                        for (std::uint32_t child : children[k][c]) {
                            const auto &cs = g.cellLoas[k - 1].cells[child].shape;
                            memberShapes.insert(memberShapes.end(), cs.begin(), cs.end());
                        }
                        memberShapes = simplifiedOrKept(memberShapes, 0.5 * tol);
                    }
                    shape = clip::intersection(clip::closing(memberShapes, r), shape);
                }
                if (!cutouts.empty()) shape = clip::difference(shape, cutouts);
                double shapeArea = 0.0;
                for (const Polygon &p : shape)
                    shapeArea += area(p);
                out.volumes = {cell.sumHA, cell.mean() * cell.cellAreaM2, cell.mean() * shapeArea};
                cell.shape = std::move(shape);
                return out;
            });
        double vBuildings = 0.0, vBefore = 0.0, vAfter = 0.0;
        for (std::size_t c = 0; c < shaped.size(); ++c) {
            vBuildings += shaped[c].volumes[0];
            vBefore += shaped[c].volumes[1];
            vAfter += shaped[c].volumes[2];
            loa.cells[c] = std::move(shaped[c].cell);
        }
        report(0.3 + 0.7 * double(k + 1) / double(thresholds.size()));
        if (vBuildings > 0) {
            loa.volumeErrorBefore = std::abs(vBefore - vBuildings) / vBuildings;
            loa.volumeErrorAfter = std::abs(vAfter - vBuildings) / vBuildings;
        }
    }
    return g;
}

} // namespace loamap::prep
