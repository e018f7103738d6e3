// SPDX-License-Identifier: MIT
// Cells (thesis 3.3–3.5): the plane partitioned by the infrastructure network, minus the
// buffered infrastructure and the (slightly buffered) open areas, cleaned by a
// morphological opening.
//
// As in the thesis, the cells start as the bounded faces of the CGAL Arrangement_2 of the
// infrastructure linework, the outlines of the open areas and the bounding box; each face
// minus the buffers (Clipper, integer centimetres) is cleaned by the opening. The union of
// those pieces equals (box − ⊕lines − ⊕areas): Settings::cellsFromArrangement = false computes
// that directly, skipping the exact arrangement (a test checks both agree).
#include "cells/cells.h"

#include "cells/windows.h"
#include "cgal/Cgal.h"
#include "generalize/loascale.h"
#include "geom/clip.h"
#include "model/model.h"
#include "split/Split.h"
#include "split/ToWriter.h"

#include <loamap/Parallel.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace loamap::prep {

namespace {

// A polygon's edges bucketed by horizontal bands, so a point test visits the edges of one band
// instead of all of them: the same crossing rule per ring as contains(), so the same answers.
// Large cells (thousands of vertices along curved roads) made point tests dominate the
// assignment of buildings to cells.
class BandedPolygon {
  public:
    explicit BandedPolygon(const Polygon &poly) {
        mRings.push_back(&poly.outer);
        for (const Ring &h : poly.holes)
            mRings.push_back(&h);
        double lo = 1e300, hi = -1e300;
        std::size_t edges = 0;
        for (const Ring *r : mRings) {
            for (const auto &v : *r)
                lo = std::min(lo, v.y), hi = std::max(hi, v.y);
            edges += r->size();
        }
        mY0 = lo;
        mBands.resize(std::clamp<std::size_t>(edges / 8, 1, 4096));
        mStep = std::max((hi - lo) / double(mBands.size()), 1e-9);
        for (std::uint32_t k = 0; k < mRings.size(); ++k) {
            const Ring &r = *mRings[k];
            for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
                const auto [a, b] = std::minmax(r[i].y, r[j].y);
                for (std::size_t band = bandOf(a); band <= bandOf(b); ++band)
                    mBands[band].push_back({k, std::uint32_t(i), std::uint32_t(j)});
            }
        }
    }
    bool contains(glm::dvec2 p) const {
        if (p.y < mY0 || mRings.front()->empty()) return false;
        const std::size_t band = bandOf(p.y);
        if (band >= mBands.size()) return false;
        std::uint64_t parity = 0; // bit k: inside ring k (rings beyond 64 fall back below)
        std::vector<bool> many;
        if (mRings.size() > 64) many.assign(mRings.size(), false);
        for (const Edge &e : mBands[band]) {
            const Ring &r = *mRings[e.ring];
            const glm::dvec2 a = r[e.i], b = r[e.j];
            if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) {
                if (many.empty())
                    parity ^= std::uint64_t(1) << e.ring;
                else
                    many[e.ring] = !many[e.ring];
            }
        }
        auto in = [&](std::size_t k) {
            return many.empty() ? bool((parity >> k) & 1) : bool(many[k]);
        };
        if (!in(0)) return false;
        for (std::size_t k = 1; k < mRings.size(); ++k)
            if (in(k)) return false;
        return true;
    }

  private:
    struct Edge {
        std::uint32_t ring, i, j;
    };
    std::size_t bandOf(double y) const {
        return std::min(mBands.size() - 1, std::size_t(std::max(0.0, (y - mY0) / mStep)));
    }
    std::vector<const Ring *> mRings;
    std::vector<std::vector<Edge>> mBands;
    double mY0 = 0.0, mStep = 1.0;
};

} // namespace

// Concave pieces along curved roads have their centroid outside.
glm::dvec2 interiorPoint(const Polygon &poly) {
    const glm::dvec2 c = centroid(poly);
    if (contains(poly, c)) return c;
    const auto tris = cgal::triangulate(poly, "cell probe");
    if (!tris || tris->empty()) return c; // the centroid is still a fair probe
    return ((*tris)[0][0] + (*tris)[0][1] + (*tris)[0][2]) / 3.0;
}

namespace {

Polygon extentBox(const SourceData &data) {
    const auto &b = data.cellExtentM();
    Polygon box;
    box.outer = {{b[0], b[1]}, {b[2], b[1]}, {b[2], b[3]}, {b[0], b[3]}};
    return box;
}

// Over the whole extent every line of the threshold is read: a rank of a split holds them
// all (Holding::linesKept, or lent: cells/thresholds.cpp); one it lacks (its geometry dropped,
// split/Lines.cpp) is a bug.
void requireHeld(const SourceData &data, int minWeight) {
    for (std::size_t i = 0; i < data.roads.size(); ++i)
        if (data.roads[i].line.empty() && data.roads[i].weight >= minWeight)
            throw std::logic_error("the cells of road weight >= " + std::to_string(minWeight) +
                                   " read road " + std::to_string(i) + ", not held on this rank");
    for (std::size_t i = 0; i < data.areas.size(); ++i)
        if (data.areas[i].polygon.outer.empty())
            throw std::logic_error("the cells of road weight >= " + std::to_string(minWeight) +
                                   " read area " + std::to_string(i) + ", not held on this rank");
}

} // namespace

std::vector<Polygon> cellPiecesBeforeOpening(const SourceData &data, int minWeight,
                                             const Settings &s) {
    const Polygon box = extentBox(data);
    if (minWeight > kMaxWeight) return {box}; // the whole area
    std::vector<std::vector<glm::dvec2>> lines;
    std::vector<double> widths;
    requireHeld(data, minWeight);
    for (const Road &r : data.roads) {
        if (r.weight < minWeight) continue;
        lines.push_back(r.line);
        widths.push_back(
            s.halfWidthM[std::min<std::size_t>(r.styleClass, s.halfWidthM.size() - 1)]);
    }
    std::vector<Polygon> cut = clip::bufferLines(lines, widths);
    std::vector<Polygon> open;
    for (const Area &a : data.areas)
        open.push_back(a.polygon);
    if (minWeight <= 1) // road surfaces of a 3D model bound the finest cells
        open.insert(open.end(), data.barriers.begin(), data.barriers.end());
    if (!open.empty()) {
        std::vector<Polygon> grown = clip::offset(open, s.areaBufferM);
        cut.insert(cut.end(), grown.begin(), grown.end());
    }
    // One Boolean pass for the geometry: subtracting the buffers face by face gives the same
    // pieces (the buffers cover every face boundary), but costs O(faces × buffer vertices).
    return clip::difference({box}, cut);
}

Result<std::vector<Polygon>> cellFaces(const SourceData &data, int minWeight) {
    if (minWeight > kMaxWeight) return std::vector<Polygon>{extentBox(data)};
    requireHeld(data, minWeight);
    std::vector<std::vector<glm::dvec2>> linework;
    for (const Road &r : data.roads)
        if (r.weight >= minWeight) linework.push_back(r.line);
    for (const Area &a : data.areas) {
        std::vector<glm::dvec2> ring = a.polygon.outer;
        if (!ring.empty()) ring.push_back(ring.front());
        linework.push_back(std::move(ring));
    }
    if (minWeight <= 1)
        for (const Polygon &p : data.barriers) {
            std::vector<glm::dvec2> ring = p.outer;
            if (!ring.empty()) ring.push_back(ring.front());
            linework.push_back(std::move(ring));
        }
    return cgal::arrangementFaces(linework, data.cellExtentM(),
                                  "cells of road weight >= " + std::to_string(minWeight));
}

std::vector<Polygon> cellsInFaces(std::vector<Polygon> cells,
                                  const Result<std::vector<Polygon>> *faces, std::string *warning) {
    if (faces && !*faces) {
        // The one-pass difference gives the same cells (tested); keep it and say so.
        if (warning) *warning = faces->error().message + "; cells taken from the buffer difference";
        return cells;
    }
    if (faces) {
        // Each cell is the part of one arrangement face that the buffers leave: find its face
        // (the faces of the road network are the thesis' cells before buffering). A piece in no
        // face, or a face boundary not covered by a buffer, would be a bug in either step.
        std::vector<std::array<double, 4>> faceBounds;
        for (const Polygon &f : **faces)
            faceBounds.push_back(bounds(f));
        std::vector<Polygon> kept;
        for (Polygon &c : cells) {
            const glm::dvec2 probe = interiorPoint(c);
            for (std::size_t k = 0; k < (*faces)->size(); ++k) {
                const auto &fb = faceBounds[k];
                if (probe.x < fb[0] || probe.x > fb[2] || probe.y < fb[1] || probe.y > fb[3])
                    continue;
                if (contains((**faces)[k], probe)) {
                    kept.push_back(std::move(c));
                    break;
                }
            }
        }
        cells = std::move(kept);
    }
    // Deterministic order: by centroid, south-west first.
    std::vector<std::pair<glm::dvec2, std::size_t>> keys;
    for (std::size_t i = 0; i < cells.size(); ++i)
        keys.emplace_back(centroid(cells[i]), i);
    std::sort(keys.begin(), keys.end(), [](const auto &x, const auto &y) {
        return x.first.y != y.first.y ? x.first.y < y.first.y : x.first.x < y.first.x;
    });
    std::vector<Polygon> sorted;
    sorted.reserve(cells.size());
    for (const auto &k : keys)
        if (area(cells[k.second]) > 1.0) sorted.push_back(std::move(cells[k.second]));
    return sorted;
}

std::vector<Polygon> computeCells(const SourceData &data, int minWeight, const Settings &s,
                                  std::string *warning) {
    std::vector<std::string> warnings;
    std::vector<std::vector<Polygon>> cells =
        thresholdCells(data, {minWeight}, s, Split::local(), resolveThreads(s.threads), &warnings);
    if (warning && !warnings.empty()) *warning = warnings.front();
    return std::move(cells[0]);
}

namespace {

// Uniform grid over polygon bounding boxes for candidate lookup.
struct Grid {
    double x0 = 0, y0 = 0, cell = 50.0;
    int nx = 1, ny = 1;
    std::vector<std::vector<std::uint32_t>> bins;

    explicit Grid(const std::vector<Polygon> &polys) {
        double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
        for (const Polygon &p : polys) {
            auto b = bounds(p);
            lo[0] = std::min(lo[0], b[0]), lo[1] = std::min(lo[1], b[1]);
            hi[0] = std::max(hi[0], b[2]), hi[1] = std::max(hi[1], b[3]);
        }
        if (polys.empty()) return;
        x0 = lo[0], y0 = lo[1];
        const double extent = std::max(hi[0] - lo[0], hi[1] - lo[1]);
        cell = std::max(10.0, extent / 256.0);
        nx = std::max(1, int(std::ceil((hi[0] - lo[0]) / cell)) + 1);
        ny = std::max(1, int(std::ceil((hi[1] - lo[1]) / cell)) + 1);
        bins.resize(std::size_t(nx) * ny);
        for (std::uint32_t i = 0; i < polys.size(); ++i) {
            auto b = bounds(polys[i]);
            forEachIndex(b, [&](std::size_t at) { bins[at].push_back(i); });
        }
    }
    template <typename F> void forEach(const std::array<double, 4> &b, F &&f) const {
        forEachIndex(b, [&](std::size_t at) { f(bins[at]); });
    }
    template <typename F> void forEachIndex(const std::array<double, 4> &b, F &&f) const {
        const int i0 = std::clamp(int((b[0] - x0) / cell), 0, nx - 1),
                  i1 = std::clamp(int((b[2] - x0) / cell), 0, nx - 1);
        const int j0 = std::clamp(int((b[1] - y0) / cell), 0, ny - 1),
                  j1 = std::clamp(int((b[3] - y0) / cell), 0, ny - 1);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i)
                f(std::size_t(j) * nx + i);
    }
};

} // namespace

struct CellLocator::Impl {
    const std::vector<Polygon> &cells;
    Grid grid;
    std::vector<std::array<double, 4>> cellBounds;
    std::vector<BandedPolygon> banded;
    explicit Impl(const std::vector<Polygon> &c) : cells(c), grid(c) {
        banded.reserve(cells.size());
        for (const Polygon &p : cells)
            cellBounds.push_back(bounds(p)), banded.emplace_back(p);
    }
};

CellLocator::CellLocator(const std::vector<Polygon> &cells)
    : mImpl(std::make_unique<Impl>(cells)) {}
CellLocator::~CellLocator() = default;

std::optional<std::uint32_t> CellLocator::locate(const Polygon &item) const {
    const Impl &m = *mImpl;
    if (m.cells.empty()) return std::nullopt;
    const auto b = bounds(item);
    std::vector<std::uint32_t> candidates;
    m.grid.forEach(b, [&](const std::vector<std::uint32_t> &bin) {
        candidates.insert(candidates.end(), bin.begin(), bin.end());
    });
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    // Fast path: vote with the item's vertices (at most 64, evenly spread). When one cell holds
    // at least 80 % of the vertices that lie in any cell, it is the cell of largest overlap up
    // to a sliver; the remaining vertices lie in road buffers. Only items split between cells
    // pay for exact polygon intersection, which costs O(cell vertices) per call and dominated
    // the 23k-building Monaco run.
    const Ring &ring = item.outer;
    const std::size_t step = std::max<std::size_t>(1, ring.size() / 64);
    std::vector<int> votes(candidates.size(), 0);
    int total = 0;
    for (std::size_t v = 0; v < ring.size(); v += step) {
        for (std::size_t k = 0; k < candidates.size(); ++k) {
            const auto &cb = m.cellBounds[candidates[k]];
            const glm::dvec2 p = ring[v];
            if (p.x < cb[0] || p.x > cb[2] || p.y < cb[1] || p.y > cb[3]) continue;
            if (m.banded[candidates[k]].contains(p)) {
                ++votes[k];
                ++total;
                break; // cells do not overlap
            }
        }
    }
    if (total > 0) {
        const auto top = std::max_element(votes.begin(), votes.end());
        if (*top * 5 >= total * 4) return candidates[std::size_t(top - votes.begin())];
    }
    std::optional<std::uint32_t> best;
    double bestArea = 0.0;
    for (std::uint32_t c : candidates) {
        if (!boxesMeet(b, m.cellBounds[c])) continue;
        const double a = clip::intersectionArea(item, m.cells[c]);
        if (a > bestArea) bestArea = a, best = c; // ties keep the lower index: deterministic
    }
    return best;
}

std::vector<std::optional<std::uint32_t>> assignToCells(const std::vector<Polygon> &items,
                                                        const std::vector<Polygon> &cells,
                                                        int threads, const Split &split) {
    const CellLocator locator(cells);
    // Each item's answer depends only on itself: any rank, any thread gives the same. The
    // answers travel; nothing stays with its maker, so no locality to keep.
    std::vector<double> cost(items.size());
    for (std::size_t i = 0; i < items.size(); ++i)
        cost[i] = double(items[i].outer.size());
    return mapShared<std::optional<std::uint32_t>>(
        split, cost, items.size() < 256 ? 1 : threads,
        [&](std::size_t i) { return locator.locate(items[i]); });
}

std::vector<std::optional<std::uint32_t>> assignBuildingsToCells(const SourceData &data,
                                                                 const std::vector<Polygon> &cells,
                                                                 int threads, const Split &split) {
    const CellLocator locator(cells);
    return mapHeldBuildings<std::optional<std::uint32_t>>(
        data, split, data.buildings.size() < 256 ? 1 : threads,
        [&](std::size_t slot) { return locator.locate(data.buildings[slot].footprint()); });
}

} // namespace loamap::prep

namespace loamap::prep {

std::vector<std::optional<std::uint32_t>>
assignToCells(const std::vector<Polygon> &items, const std::vector<Polygon> &cells, int threads) {
    return assignToCells(items, cells, threads, Split::local());
}

} // namespace loamap::prep
