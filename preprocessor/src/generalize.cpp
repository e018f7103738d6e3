// SPDX-License-Identifier: MIT
// LOAs (thesis 3.6–3.8): cells per road-weight threshold, buildings mapped bottom-up with
// aggregated statistics N = sum h a, D = sum a, and the sparse-cell rule.
#include "abstraction.h"
#include "clip.h"
#include "model.h"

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

} // namespace

Generalization generalize(const SourceData &data, const Settings &s,
                          const std::function<void(double)> &onProgress) {
    auto report = [&](double f) {
        if (onProgress) onProgress(f);
    };
    Generalization g;
    const std::vector<int> thresholds = weightThresholds(data);

    // Cells of each LOA are independent: compute them concurrently.
    std::vector<std::vector<Polygon>> cells(thresholds.size());
    std::vector<std::string> cellWarnings(thresholds.size());
    parallelFor(thresholds.size(), resolveThreads(s.threads), [&](std::size_t k) {
        cells[k] = computeCells(data, thresholds[k], s, &cellWarnings[k]);
    });
    for (std::string &w : cellWarnings)
        if (!w.empty()) g.warnings.push_back(std::move(w));
    report(0.3); // cells take about a third of this stage on the sample cities

    std::vector<Polygon> footprints;
    for (const Building &b : data.buildings)
        footprints.push_back(b.footprint);
    g.buildingCell = assignToCells(footprints, cells[0], resolveThreads(s.threads));
    // Each LOA's cells map to the coarser LOA's cell they overlap most (bottom-up), and each
    // building to its cell at every LOA: the LOA ranges come from these cells.
    std::vector<std::vector<std::optional<std::uint32_t>>> parentOf(thresholds.size());
    std::vector<std::vector<std::optional<std::uint32_t>>> cellOf(thresholds.size());
    cellOf[0] = g.buildingCell;
    for (std::size_t k = 1; k < thresholds.size(); ++k) {
        parentOf[k] = assignToCells(cells[k - 1], cells[k], resolveThreads(s.threads));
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
        std::vector<std::array<double, 3>> volumes(cells[k].size(), {0.0, 0.0, 0.0});
        parallelFor(cells[k].size(), resolveThreads(s.threads), [&](std::size_t c) {
            Cell &cell = loa.cells[c];
            cell.cellAreaM2 = area(cells[k][c]);
            for (std::uint32_t bi : members[k][c]) {
                const Building &b = data.buildings[bi];
                cell.sumHA += b.heightM * b.areaM2;
                cell.sumA += b.areaM2;
                cell.sumH2A += b.heightM * b.heightM * b.areaM2;
            }
            if (cell.sumA <= 0.0) return; // nothing built: no block (never filled)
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
            volumes[c] = {cell.sumHA, cell.mean() * cell.cellAreaM2, cell.mean() * shapeArea};
            cell.shape = std::move(shape);
        });
        double vBuildings = 0.0, vBefore = 0.0, vAfter = 0.0;
        for (const auto &v : volumes) {
            vBuildings += v[0];
            vBefore += v[1];
            vAfter += v[2];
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
