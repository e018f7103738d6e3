// SPDX-License-Identifier: MIT
// The windows of a threshold's cells and what one window computes (see cells/windows.h).
#include "cells/windows.h"

#include "cells/cells.h"
#include "cgal/Cgal.h"
#include "geom/clip.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace loamap::prep {

namespace {

constexpr double kMarginShare = 0.125; ///< of a tile, on each side
constexpr double kHoldM = 1e-3;        ///< how far inside a window's side a face must stay
constexpr int kMaxLevel = 8;           ///< 65,536 windows

} // namespace

CellWindows::CellWindows(const std::array<double, 4> &extentM, int finest)
    : mExtent(extentM), mFinest(std::clamp(finest, 0, kMaxLevel)) {}

int CellWindows::levelOf(int round) const {
    if (round <= 0) return mFinest;
    return round + 1 >= rounds() ? 0 : mFinest - 1 - (round - 1) / 3;
}

int CellWindows::shiftOf(int round) const {
    return round <= 0 || round + 1 >= rounds() ? 0 : (round - 1) % 3;
}

std::uint32_t CellWindows::perSide(int round) const {
    return (std::uint32_t(1) << levelOf(round)) + (shiftOf(round) > 0 ? 1 : 0);
}

namespace {

// Along one axis of round (level, shift k/3): tile i of c spans boundary(i)..boundary(i + 1).
// The extent's sides are exact; the others at (i - k/3) tiles of the level.
double boundary(double lo, double hi, int level, int k, std::uint32_t i, std::uint32_t c) {
    if (i == 0) return lo;
    if (i >= c) return hi;
    const double n3 = 3.0 * std::ldexp(1.0, level);
    return lo + (hi - lo) * (3.0 * double(i) - double(k)) / n3;
}

std::uint32_t indexOf(double v, double lo, double hi, int level, int k, std::uint32_t c) {
    if (!(hi > lo)) return 0;
    const double n3 = 3.0 * std::ldexp(1.0, level);
    const double at = std::floor(((v - lo) / (hi - lo) * n3 + double(k)) / 3.0);
    return std::uint32_t(std::clamp(at, 0.0, double(c - 1)));
}

} // namespace

std::array<double, 4> CellWindows::tile(int round, std::uint32_t t) const {
    const int l = levelOf(round), k = shiftOf(round);
    const std::uint32_t c = perSide(round), i = t % c, j = t / c;
    return {boundary(mExtent[0], mExtent[2], l, k, i, c),
            boundary(mExtent[1], mExtent[3], l, k, j, c),
            boundary(mExtent[0], mExtent[2], l, k, i + 1, c),
            boundary(mExtent[1], mExtent[3], l, k, j + 1, c)};
}

std::array<double, 4> CellWindows::window(int round, std::uint32_t t) const {
    const std::uint32_t c = perSide(round), i = t % c, j = t / c;
    const std::array<double, 4> b = tile(round, t);
    const double n = std::ldexp(1.0, levelOf(round));
    const double mx = kMarginShare * (mExtent[2] - mExtent[0]) / n;
    const double my = kMarginShare * (mExtent[3] - mExtent[1]) / n;
    return {i == 0 ? mExtent[0] : b[0] - mx, j == 0 ? mExtent[1] : b[1] - my,
            i + 1 == c ? mExtent[2] : b[2] + mx, j + 1 == c ? mExtent[3] : b[3] + my};
}

std::uint32_t CellWindows::tileOf(int round, glm::dvec2 p) const {
    const int l = levelOf(round), k = shiftOf(round);
    const std::uint32_t c = perSide(round);
    return indexOf(p.y, mExtent[1], mExtent[3], l, k, c) * c +
           indexOf(p.x, mExtent[0], mExtent[2], l, k, c);
}

bool CellWindows::holds(int round, std::uint32_t t, const std::array<double, 4> &f) const {
    const std::uint32_t c = perSide(round), i = t % c, j = t / c;
    const std::array<double, 4> w = window(round, t);
    return (i == 0 || f[0] > w[0] + kHoldM) && (j == 0 || f[1] > w[1] + kHoldM) &&
           (i + 1 == c || f[2] < w[2] - kHoldM) && (j + 1 == c || f[3] < w[3] - kHoldM);
}

bool CellWindows::emits(int round, std::uint32_t t, const std::array<double, 4> &f,
                        const std::vector<std::vector<std::uint8_t>> &computed) const {
    // A window that holds the face holds its centre, and a window reaches an eighth of a tile
    // beyond its own (every tile is at least a third of one wide): its tile is the centre's or
    // a neighbour.
    const glm::dvec2 centre{0.5 * (f[0] + f[2]), 0.5 * (f[1] + f[3])};
    auto firstHolding = [&](int r) {
        const std::int64_t c = perSide(r), at = tileOf(r, centre);
        std::int64_t first = -1;
        for (std::int64_t j = at / c - 1; j <= at / c + 1; ++j)
            for (std::int64_t i = at % c - 1; i <= at % c + 1; ++i) {
                if (i < 0 || j < 0 || i >= c || j >= c) continue;
                const std::uint32_t tt = std::uint32_t(j * c + i);
                if (computed[r][tt] && holds(r, tt, f) && (first < 0 || tt < first)) first = tt;
            }
        return first;
    };
    for (int r = 0; r < round; ++r)
        if (firstHolding(r) >= 0) return false; // an earlier round emits it
    return firstHolding(round) == std::int64_t(t);
}

int cellWindowLevel(const SourceData &data, int minWeight, const Settings &s, const Split &split) {
    if (!s.cellsFromArrangement || s.cellWindowVertices == 0 || minWeight > kMaxWeight) return 0;
    double vertices = 0.0;
    for (std::size_t i = 0; i < data.roads.size(); ++i)
        if (data.roads[i].weight >= minWeight)
            vertices += double(roadSummary(data, split, i).vertices);
    auto add = [&](const Polygon &p) {
        vertices += double(p.outer.size());
        for (const Ring &h : p.holes)
            vertices += double(h.size());
    };
    for (std::size_t i = 0; i < data.areas.size(); ++i) {
        const LineSummary sum = areaSummary(data, split, i);
        vertices += double(sum.vertices) + double(sum.holeVertices);
    }
    if (minWeight <= 1)
        for (const Polygon &p : data.barriers)
            add(p);
    int level = 0;
    while (level < kMaxLevel &&
           vertices > double(s.cellWindowVertices) * std::ldexp(1.0, 2 * level))
        ++level;
    return level;
}

namespace {

std::array<double, 4> grown(std::array<double, 4> b, double by) {
    return {b[0] - by, b[1] - by, b[2] + by, b[3] + by};
}

} // namespace

BoxIndex::BoxIndex(std::vector<std::array<double, 4>> boxes, const CellWindows &grid)
    : mBoxes(std::move(boxes)), mGrid(&grid), mN(grid.perSide(0)) {
    // Each box in every finest tile its box covers (clamped to the extent): counted, then
    // filled, in box order, so each tile's list is ascending.
    const std::size_t tiles = std::size_t(mN) * mN;
    mStart.assign(tiles + 1, 0);
    auto forTiles = [&](const std::array<double, 4> &b, auto &&f) {
        const std::uint32_t lo = grid.tileOf(0, {b[0], b[1]}), hi = grid.tileOf(0, {b[2], b[3]});
        for (std::uint32_t j = lo / mN; j <= hi / mN; ++j)
            for (std::uint32_t i = lo % mN; i <= hi % mN; ++i)
                f(std::size_t(j) * mN + i);
    };
    for (const auto &b : mBoxes)
        forTiles(b, [&](std::size_t t) { ++mStart[t + 1]; });
    for (std::size_t t = 0; t < tiles; ++t)
        mStart[t + 1] += mStart[t];
    mEntries.resize(mStart[tiles]);
    std::vector<std::uint32_t> fill(mStart.begin(), mStart.end() - 1);
    for (std::uint32_t k = 0; k < mBoxes.size(); ++k)
        forTiles(mBoxes[k], [&](std::size_t t) { mEntries[fill[t]++] = k; });
}

std::vector<std::uint32_t> BoxIndex::meeting(const std::array<double, 4> &q) const {
    std::vector<std::uint32_t> out;
    if (!mGrid) return out;
    // A box that meets q is listed in every tile its box covers; it is taken in one only: the
    // tile of the lower-left corner of the two boxes' intersection, which both cover.
    const std::uint32_t lo = mGrid->tileOf(0, {q[0], q[1]}), hi = mGrid->tileOf(0, {q[2], q[3]});
    for (std::uint32_t j = lo / mN; j <= hi / mN; ++j)
        for (std::uint32_t i = lo % mN; i <= hi % mN; ++i) {
            const std::uint32_t t = j * mN + i;
            for (std::uint32_t e = mStart[t]; e < mStart[t + 1]; ++e) {
                const auto &b = mBoxes[mEntries[e]];
                if (boxesMeet(b, q) &&
                    mGrid->tileOf(0, {std::max(b[0], q[0]), std::max(b[1], q[1])}) == t)
                    out.push_back(mEntries[e]);
            }
        }
    std::sort(out.begin(), out.end());
    return out;
}

WindowLinework windowLinework(const SourceData &data, int minWeight, const Settings &s,
                              const CellWindows &grid, const Split &split) {
    WindowLinework lw;
    std::vector<std::array<double, 4>> roadBox, openBox;
    constexpr double kSlackM = 1.0; // beyond the buffers' reach: arcs, rounding
    for (std::size_t i = 0; i < data.roads.size(); ++i) {
        const Road &r = data.roads[i];
        if (r.weight < minWeight) continue;
        const LineSummary sum = roadSummary(data, split, i);
        if (sum.vertices == 0) continue;
        const double hw =
            s.halfWidthM[std::min<std::size_t>(r.styleClass, s.halfWidthM.size() - 1)];
        lw.roads.push_back(roadHeld(split, i) ? &r.line : nullptr);
        lw.roadIndex.push_back(std::uint32_t(i));
        lw.roadVertices.push_back(sum.vertices);
        lw.halfWidthM.push_back(hw);
        roadBox.push_back(grown(sum.boxM, hw + kSlackM));
    }
    auto addOpen = [&](const Polygon *p, std::size_t index, const LineSummary &sum) {
        if (sum.vertices == 0) return;
        lw.open.push_back(p);
        lw.openIndex.push_back(std::uint32_t(index));
        lw.openVertices.push_back(sum.vertices);
        openBox.push_back(grown(sum.boxM, s.areaBufferM + kSlackM));
    };
    for (std::size_t i = 0; i < data.areas.size(); ++i) {
        addOpen(areaHeld(split, i) ? &data.areas[i].polygon : nullptr, i,
                areaSummary(data, split, i));
    }
    if (minWeight <= 1)
        for (std::size_t i = 0; i < data.barriers.size(); ++i) {
            LineSummary sum;
            sum.boxM = bounds(data.barriers[i]);
            sum.vertices = std::uint32_t(data.barriers[i].outer.size());
            addOpen(&data.barriers[i], data.areas.size() + i, sum);
        }
    lw.roadBoxes = BoxIndex(std::move(roadBox), grid);
    lw.openBoxes = BoxIndex(std::move(openBox), grid);
    return lw;
}

namespace {

// A line a window reaches: held, or lent to the group computing the window (a null one is a
// bug in the lending, never a data error).
const std::vector<glm::dvec2> &heldRoad(const WindowLinework &lw, std::size_t k) {
    if (!lw.roads[k])
        throw std::logic_error("road " + std::to_string(lw.roadIndex[k]) +
                               " reaches a window of this rank's group but was not lent to it");
    return *lw.roads[k];
}
const Polygon &heldOpen(const WindowLinework &lw, std::size_t k) {
    if (!lw.open[k])
        throw std::logic_error("area " + std::to_string(lw.openIndex[k]) +
                               " reaches a window of this rank's group but was not lent to it");
    return *lw.open[k];
}

Polygon boxPolygon(const std::array<double, 4> &b) {
    Polygon p;
    p.outer = {{b[0], b[1]}, {b[2], b[1]}, {b[2], b[3]}, {b[0], b[3]}};
    return p;
}

// (the boxes − the buffered linework that meets them), in one Clipper pass.
std::vector<Polygon> differenceIn(const WindowLinework &lw, const Settings &s,
                                  const std::vector<std::array<double, 4>> &boxes) {
    auto near = [&](const BoxIndex &index) {
        std::vector<std::uint32_t> all;
        for (const auto &box : boxes) {
            const std::vector<std::uint32_t> some = index.meeting(box);
            all.insert(all.end(), some.begin(), some.end());
        }
        std::sort(all.begin(), all.end());
        all.erase(std::unique(all.begin(), all.end()), all.end());
        return all;
    };
    std::vector<std::vector<glm::dvec2>> lines;
    std::vector<double> widths;
    std::vector<Polygon> open;
    for (const std::uint32_t k : near(lw.roadBoxes))
        lines.push_back(heldRoad(lw, k)), widths.push_back(lw.halfWidthM[k]);
    for (const std::uint32_t k : near(lw.openBoxes))
        open.push_back(heldOpen(lw, k));
    std::vector<Polygon> cut = clip::bufferLines(lines, widths);
    if (!open.empty()) {
        std::vector<Polygon> offset = clip::offset(open, s.areaBufferM);
        cut.insert(cut.end(), offset.begin(), offset.end());
    }
    std::vector<Polygon> clipTo;
    for (const auto &box : boxes)
        clipTo.push_back(boxPolygon(box));
    return clip::difference(boxes.size() > 1 ? clip::unite(clipTo) : clipTo, cut);
}

} // namespace

WindowCells cellsOfWindow(const WindowLinework &lw, const Settings &s, const CellWindows &win,
                          int round, std::uint32_t t,
                          const std::vector<std::vector<std::uint8_t>> &computed,
                          const std::vector<glm::dvec2> &requests, int minWeight) {
    const std::array<double, 4> w = win.window(round, t);
    std::vector<std::vector<glm::dvec2>> linework;
    for (const std::uint32_t k : lw.roadBoxes.meeting(w))
        linework.push_back(heldRoad(lw, k));
    for (const std::uint32_t k : lw.openBoxes.meeting(w)) {
        std::vector<glm::dvec2> ring = heldOpen(lw, k).outer;
        ring.push_back(ring.front());
        linework.push_back(std::move(ring));
    }
    WindowCells out;
    const auto faces =
        cgal::arrangementFaces(linework, w,
                               "cells of road weight >= " + std::to_string(minWeight) +
                                   ", window " + std::to_string(round) + "/" + std::to_string(t));
    if (!faces) {
        out.error = faces.error().message;
        return out;
    }
    linework.clear();
    std::vector<std::array<double, 4>> faceBox;
    for (const Polygon &f : *faces)
        faceBox.push_back(bounds(f));
    auto faceOf = [&](glm::dvec2 p) -> std::optional<std::size_t> {
        for (std::size_t k = 0; k < faces->size(); ++k) {
            const auto &fb = faceBox[k];
            if (p.x < fb[0] || p.x > fb[2] || p.y < fb[1] || p.y > fb[3]) continue;
            if (contains((*faces)[k], p)) return k;
        }
        return std::nullopt;
    };
    std::vector<std::int8_t> holds(faces->size(), -1), emits(faces->size(), -1);
    auto held = [&](std::size_t k) {
        if (holds[k] < 0) holds[k] = win.holds(round, t, faceBox[k]) ? 1 : 0;
        return holds[k] == 1;
    };
    auto emitted = [&](std::size_t k) {
        if (emits[k] < 0) emits[k] = held(k) && win.emits(round, t, faceBox[k], computed) ? 1 : 0;
        return emits[k] == 1;
    };
    const bool last = round + 1 >= win.rounds();
    // Round 0 cuts the whole window: most of its faces are its own, and every piece of a face
    // that does not hold starts a chain. A later round is computed for its chains and emits few
    // faces (those no earlier window held): it cuts only their boxes, which hold their pieces.
    std::vector<std::array<double, 4>> cutIn;
    if (round == 0)
        cutIn.push_back(w);
    else
        for (std::size_t k = 0; k < faces->size(); ++k)
            if (emitted(k)) cutIn.push_back(faceBox[k]);
    std::vector<Polygon> pieces =
        cutIn.empty() ? std::vector<Polygon>{} : differenceIn(lw, s, cutIn);
    for (Polygon &piece : pieces) {
        const glm::dvec2 probe = interiorPoint(piece);
        const auto k = faceOf(probe);
        if (!k) continue; // in no face: dropped, as over the whole extent
        if (emitted(*k)) {
            out.pieces.push_back(std::move(piece));
        } else if (round == 0 && !held(*k) && !last) {
            out.next.push_back(probe); // the face goes on beyond this window: a chain starts
        }
    }
    // A chain's point lies well inside a piece, so inside a face of every window that holds it;
    // while that face does not hold, the chain goes on to the next round's window of the point.
    for (const glm::dvec2 &q : requests) {
        const auto k = faceOf(q);
        if (k && !held(*k) && !last) out.next.push_back(q);
    }
    std::sort(out.next.begin(), out.next.end(), [](const glm::dvec2 &a, const glm::dvec2 &b) {
        return a.y != b.y ? a.y < b.y : a.x < b.x;
    });
    out.next.erase(std::unique(out.next.begin(), out.next.end()), out.next.end());
    return out;
}

WindowCost::WindowCost(const WindowLinework &lw, const CellWindows &win) : mWin(win) {
    mN = win.perSide(0);
    mSum.assign(std::size_t(mN + 1) * (mN + 1), 0.0);
    auto add = [&](const std::array<double, 4> &b, double v) {
        const std::uint32_t t = win.tileOf(0, {0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3])});
        mSum[std::size_t(t / mN + 1) * (mN + 1) + t % mN + 1] += v;
    };
    for (std::size_t k = 0; k < lw.roads.size(); ++k)
        add(lw.roadBoxes.box(k), double(lw.roadVertices[k]));
    for (std::size_t k = 0; k < lw.open.size(); ++k)
        add(lw.openBoxes.box(k), double(lw.openVertices[k]));
    for (std::uint32_t j = 1; j <= mN; ++j)
        for (std::uint32_t i = 1; i <= mN; ++i)
            mSum[j * (mN + 1) + i] += mSum[(j - 1) * (mN + 1) + i] + mSum[j * (mN + 1) + i - 1] -
                                      mSum[(j - 1) * (mN + 1) + i - 1];
}

double WindowCost::of(int round, std::uint32_t t) const {
    const std::array<double, 4> w = mWin.window(round, t);
    const std::uint32_t a = mWin.tileOf(0, {w[0], w[1]});
    const std::uint32_t b = mWin.tileOf(0, {w[2], w[3]});
    const std::size_t i0 = a % mN, j0 = a / mN, i1 = b % mN + 1, j1 = b / mN + 1;
    const std::size_t s = mN + 1;
    return mSum[j1 * s + i1] - mSum[j0 * s + i1] - mSum[j1 * s + i0] + mSum[j0 * s + i0];
}

} // namespace loamap::prep
