// SPDX-License-Identifier: MIT
// Cells in windows (cells/windows.h): every face emitted by one window, and the cells
// the same as over the whole extent, on the bundled cities and on synthetic ones with faces
// larger than their windows; the same on any number of ranks.
#include "SplitHarness.h"
#include "cells/cells.h"
#include "cells/windows.h"
#include "io/OsmReader.h"
#include "model/model.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace loamap;
using namespace loamap::prep;
using namespace loamap::splittest;

namespace {

// Each cell of `b` matched to the cell of `a` nearest its centroid: the count, the largest
// centroid distance and the largest relative area difference.
struct Match {
    std::size_t unmatched = 0;
    double maxCentroidM = 0.0, maxAreaShare = 0.0;
};
Match match(const std::vector<Polygon> &a, const std::vector<Polygon> &b) {
    Match m;
    std::vector<glm::dvec2> ca;
    for (const Polygon &p : a)
        ca.push_back(centroid(p));
    std::vector<bool> used(a.size(), false);
    for (const Polygon &p : b) {
        const glm::dvec2 c = centroid(p);
        std::size_t best = a.size();
        double bestD = 1e300;
        for (std::size_t i = 0; i < a.size(); ++i) {
            const double d = glm::length(ca[i] - c);
            if (!used[i] && d < bestD) bestD = d, best = i;
        }
        if (best == a.size() || bestD > 1.0) {
            ++m.unmatched;
            continue;
        }
        used[best] = true;
        m.maxCentroidM = std::max(m.maxCentroidM, bestD);
        m.maxAreaShare = std::max(m.maxAreaShare, std::abs(area(a[best]) - area(p)) / area(p));
    }
    return m;
}

std::size_t finestVertices(const SourceData &d) {
    std::size_t v = 0;
    for (const Road &r : d.roads)
        v += r.line.size();
    for (const Area &a : d.areas)
        v += a.polygon.outer.size();
    return v;
}

} // namespace

// Random face boxes against random sets of computed windows (the first and last rounds
// always): each box is emitted by exactly one computed window, one that holds it.
TEST(CellWindowsTest, EveryFaceIsEmittedByExactlyOneWindowThatHoldsIt) {
    const CellWindows win({-300.0, 100.0, 1300.0, 900.0}, 3);
    ASSERT_EQ(win.rounds(), 8);
    std::uint64_t seed = 7;
    auto rnd = [&] {
        seed = seed * 6364136223846793005ull + 1442695040888963407ull;
        return double(seed >> 11) / double(1ull << 53);
    };
    for (int trial = 0; trial < 20; ++trial) {
        std::vector<std::vector<std::uint8_t>> computed(std::size_t(win.rounds()));
        for (int r = 0; r < win.rounds(); ++r) {
            computed[r].resize(win.tiles(r));
            for (auto &c : computed[r])
                c = r == 0 || r + 1 == win.rounds() || rnd() < 0.5;
        }
        for (int f = 0; f < 200; ++f) {
            const double w = 1600.0 * std::pow(rnd(), 3.0), h = 800.0 * std::pow(rnd(), 3.0);
            const double x = -300.0 + (1600.0 - w) * rnd(), y = 100.0 + (800.0 - h) * rnd();
            const std::array<double, 4> box{x, y, x + w, y + h};
            int emitted = 0;
            for (int r = 0; r < win.rounds(); ++r)
                for (std::uint32_t t = 0; t < win.tiles(r); ++t)
                    if (computed[r][t] && win.holds(r, t, box) && win.emits(r, t, box, computed))
                        ++emitted;
            EXPECT_EQ(emitted, 1) << "box " << x << " " << y << " " << w << " x " << h;
        }
    }
    // The grids: round 0 the finest level's 8 x 8 tiles, round 1 level 2's 4 x 4, rounds 2
    // and 3 level 2 shifted by a third and two thirds of a tile (5 x 5, the edge tiles cut),
    // the last round the extent.
    EXPECT_EQ(win.tiles(0), 64u);
    EXPECT_EQ(win.tiles(1), 16u);
    EXPECT_EQ(win.tiles(2), 25u);
    EXPECT_EQ(win.tiles(4), 4u);
    EXPECT_EQ(win.tiles(7), 1u);
    EXPECT_EQ(win.tile(0, 63)[2], 1300.0);
    EXPECT_NEAR(win.tile(2, 1)[0], -300.0 + 400.0 * (2.0 / 3.0), 1e-9);
    EXPECT_NEAR(win.tile(3, 0)[2], -300.0 + 400.0 / 3.0, 1e-9);
    EXPECT_EQ(win.tile(2, 4)[2], 1300.0);
    EXPECT_DOUBLE_EQ(win.window(1, 5)[0], win.tile(1, 5)[0] - 50.0);
    EXPECT_EQ(win.window(1, 0)[0], -300.0);
    EXPECT_EQ(win.tileOf(2, {-300.0 + 400.0 * (2.0 / 3.0) + 1.0, 101.0}), 1u);
    // A box a third of a tile wide on a line of level 2 lies inside a tile of round 2 or 3.
    for (double at : {100.0, 500.0, 900.0})
        for (double y : {300.0, 500.0}) {
            const std::array<double, 4> box{at - 30.0, y - 30.0, at + 30.0, y + 30.0};
            EXPECT_FALSE(win.holds(1, win.tileOf(1, {at, y}), box));
            bool some = false;
            for (int r : {2, 3})
                some = some || win.holds(r, win.tileOf(r, {at, y}), box);
            EXPECT_TRUE(some) << at << " " << y;
        }
}

// The bundled cities: the finest threshold's cells in 4^3 windows (or more) are the cells over
// the whole extent, to Clipper's rounding (a centimetre), and windows above the finest level
// were needed (blocks larger than an eighth of a tile).
// The index gives exactly the boxes a scan of all would, ascending and each once: boxes
// inside one tile, across many, across the whole extent, beyond it, and degenerate ones.
TEST(CellWindowsTest, TheBoxIndexFindsWhatAScanOfEveryBoxFinds) {
    const CellWindows win({-300.0, 100.0, 1300.0, 900.0}, 4);
    std::uint64_t state = 12345;
    auto uniform = [&](double lo, double hi) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return lo + (hi - lo) * double(state >> 11) * 0x1.0p-53;
    };
    auto randomBox = [&]() {
        const double size = std::pow(10.0, uniform(-3.0, 3.3)); // a millimetre to past the extent
        const double x = uniform(-500.0, 1500.0), y = uniform(-100.0, 1100.0);
        return std::array<double, 4>{x, y, x + size * uniform(0.0, 1.0),
                                     y + size * uniform(0.0, 1.0)};
    };
    std::vector<std::array<double, 4>> boxes;
    for (int k = 0; k < 3000; ++k)
        boxes.push_back(randomBox());
    boxes.push_back({-300.0, 100.0, 1300.0, 900.0}); // the extent
    boxes.push_back({500.0, 500.0, 500.0, 500.0});   // a point on a tile corner
    boxes.push_back({-1e4, -1e4, -9e3, -9e3});       // far outside
    const BoxIndex index(boxes, win);
    ASSERT_EQ(index.size(), boxes.size());
    std::size_t found = 0;
    for (int q = 0; q < 400; ++q) {
        const std::array<double, 4> box =
            q < 300 ? randomBox() : win.window(0, std::uint32_t(q - 300));
        std::vector<std::uint32_t> expected;
        for (std::uint32_t k = 0; k < boxes.size(); ++k)
            if (boxesMeet(boxes[k], box)) expected.push_back(k);
        ASSERT_EQ(index.meeting(box), expected) << "query " << q;
        found += expected.size();
    }
    EXPECT_GT(found, 10000u); // the queries do meet boxes
}

TEST(CellWindowsTest, WindowedCellsOfTheBundledCitiesAreTheWholeExtentsCells) {
    for (const char *name : {"monaco-latest.osm.pbf", "Helsinki.osm.pbf", "monaco.osm.pbf"}) {
        SCOPED_TRACE(name);
        auto data = readOsm(std::string(LOAMAP_TEST_DATA_DIR "/osm/") + name, Settings{});
        ASSERT_TRUE(data) << data.error().message;
        Settings whole, windows;
        whole.cellWindowVertices = 0;
        windows.cellWindowVertices = std::uint32_t(finestVertices(*data) / 50);
        ASSERT_GE(cellWindowLevel(*data, 1, windows), 3);
        ASSERT_EQ(cellWindowLevel(*data, 1, whole), 0);
        WindowStats stats;
        const auto a = computeCells(*data, 1, whole);
        const auto b = windowedCells(*data, 1, windows, &stats);
        ASSERT_GT(a.size(), 20u);
        EXPECT_EQ(a.size(), b.size());
        const Match m = match(a, b);
        EXPECT_EQ(m.unmatched, 0u);
        EXPECT_LT(m.maxCentroidM, 0.05);
        EXPECT_LT(m.maxAreaShare, 1e-3);
        const std::vector<std::uint32_t> &per = stats.computedPerRound;
        ASSERT_GE(per.size(), 8u);
        const int finest = int(per.size() + 1) / 3;
        EXPECT_EQ(per.front(), 1u << (2 * finest)); // every finest window
        std::uint32_t later = 0;
        for (std::size_t r = 1; r < per.size(); ++r)
            later += per[r];
        EXPECT_GT(later, 0u); // blocks larger than an eighth of a tile went on
        std::string perRound;
        for (std::uint32_t c : per)
            perRound += " " + std::to_string(c);
        std::printf("%s: %zu cells, windows per round%s, centroids within %.4f m, areas %.2e\n",
                    name, b.size(), perRound.c_str(), m.maxCentroidM, m.maxAreaShare);
    }
}

// A park of 600 x 600 m in the middle of a 50 m street grid: at level 3 a tile is 200 m, and
// the park's face crosses the midlines of the extent, which bound a tile at every level but 0;
// the grid of level 1 shifted by a third of a tile (800 m; round 5) holds it, so the extent
// itself is never computed. Every block and the park are the whole extent's cells.
TEST(CellWindowsTest, AFaceAcrossTheExtentsMidlinesNeedsNoWindowAsLargeAsTheExtent) {
    SourceData d;
    d.boundsM = {0, 0, 1600, 1600};
    std::int64_t id = 1;
    for (int i = 0; i <= 32; ++i) {
        const double v = 50.0 * i;
        auto road = [&](std::vector<glm::dvec2> line) {
            Road r;
            r.osmId = id++;
            r.line = std::move(line);
            r.weight = 1;
            r.styleClass = 1;
            d.roads.push_back(std::move(r));
        };
        if (v <= 500.0 || v >= 1100.0) {
            road({{v, 0}, {v, 1600}});
            road({{0, v}, {1600, v}});
        } else { // interrupted by the park
            road({{v, 0}, {v, 500}}), road({{v, 1100}, {v, 1600}});
            road({{0, v}, {500, v}}), road({{1100, v}, {1600, v}});
        }
    }
    Area pond;
    pond.osmId = id++;
    pond.polygon = rect(700, 700, 760, 740); // inside the park: a hole of its cell
    pond.cls = AreaClass::Water;
    d.areas.push_back(pond);
    Settings whole, windows;
    whole.cellWindowVertices = 0;
    windows.cellWindowVertices = std::uint32_t(finestVertices(d) / 40);
    ASSERT_EQ(cellWindowLevel(d, 1, windows), 3);
    WindowStats stats;
    const auto a = computeCells(d, 1, whole);
    const auto b = windowedCells(d, 1, windows, &stats);
    EXPECT_EQ(a.size(), 32u * 32u - 12u * 12u + 1u); // the blocks and the park
    EXPECT_EQ(a.size(), b.size());
    const Match m = match(a, b);
    EXPECT_EQ(m.unmatched, 0u);
    EXPECT_LT(m.maxCentroidM, 0.05);
    const std::vector<std::uint32_t> &per = stats.computedPerRound;
    ASSERT_EQ(per.size(), 8u);
    EXPECT_EQ(per[0], 64u);
    EXPECT_GT(per[5], 0u); // level 1 shifted by a third: the park
    EXPECT_EQ(per[6], 0u);
    EXPECT_EQ(per[7], 0u); // never the extent
    std::size_t withHole = 0;
    for (const Polygon &p : b)
        withHole += p.holes.size();
    EXPECT_EQ(withHole, 1u);
}

// On 3 ranks (threads standing in for them), each rank computes some windows and receives the
// others': every rank ends with the one-process cells, polygon for polygon.
TEST(SplitTest, WindowedCellsAreTheSameOnEveryRankCount) {
    const SourceData d = straddlingCity();
    Settings s;
    s.threads = 1;
    s.cellWindowVertices = std::uint32_t(finestVertices(d) / 30);
    const std::vector<int> thresholds{1, 3, kMaxWeight + 1};
    ASSERT_GE(cellWindowLevel(d, 1, s), 2);
    const auto local = thresholdCells(d, thresholds, s, Split::local(), 2, nullptr);
    const auto ranks = onRanks<std::vector<std::vector<Polygon>>>(
        3, [&](const Split &split) { return thresholdCells(d, thresholds, s, split, 1, nullptr); });
    for (const auto &r : ranks) {
        ASSERT_EQ(r.size(), local.size());
        for (std::size_t k = 0; k < local.size(); ++k)
            EXPECT_TRUE(samePolygons(r[k], local[k])) << "threshold " << thresholds[k];
    }
}

// The thresholds within the budget fill the round of few windows at the top (the steps need no
// window's answer): on 2 ranks and on 2 threads their steps run in a round, on 1 thread in a
// map of their own; the cells are the same polygon for polygon.
TEST(SplitTest, StepsOverTheWholeExtentFillARoundOfFewWindows) {
    const SourceData d = straddlingCity();
    Settings s;
    s.threads = 1;
    s.cellWindowVertices = std::uint32_t(finestVertices(d) / 2);
    const std::vector<int> thresholds{1, 4, 5, kMaxWeight + 1};
    ASSERT_GT(cellWindowLevel(d, 1, s), 0);
    for (const int w : {4, 5})
        ASSERT_EQ(cellWindowLevel(d, w, s), 0) << "weight " << w;
    std::vector<WindowStats> one, two;
    const auto local = thresholdCells(d, thresholds, s, Split::local(), 1, nullptr, &one);
    EXPECT_EQ(one[1].stepsInRound, -1) << "one worker: nothing to fill";
    const auto threads = thresholdCells(d, thresholds, s, Split::local(), 2, nullptr, &two);
    EXPECT_GT(two[1].stepsInRound, 0) << "two threads: the top round of windows is filled";
    EXPECT_EQ(two[2].stepsInRound, two[1].stepsInRound);
    const auto ranks =
        onRanks<std::pair<std::vector<std::vector<Polygon>>, int>>(2, [&](const Split &split) {
            std::vector<WindowStats> st;
            auto cells = thresholdCells(d, thresholds, s, split, 1, nullptr, &st);
            return std::make_pair(std::move(cells), st[1].stepsInRound);
        });
    for (const auto &r : ranks) {
        EXPECT_GT(r.second, 0);
        ASSERT_EQ(r.first.size(), local.size());
        for (std::size_t k = 0; k < local.size(); ++k) {
            EXPECT_TRUE(samePolygons(r.first[k], local[k])) << "threshold " << thresholds[k];
            EXPECT_TRUE(samePolygons(threads[k], local[k])) << "threshold " << thresholds[k];
        }
    }
}
