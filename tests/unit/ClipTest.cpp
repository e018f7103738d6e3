// SPDX-License-Identifier: MIT
// clip::cutToBox skips the runs of a ring far beyond one side of the box: the same bits as the
// clip over every vertex, on the bundled cities' coarse cells and on rings made to cross the
// box's sides back and forth.
#include "geom/clip.h"

#include "cells/cells.h"
#include "io/OsmReader.h"
#include "model/model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace loamap;
using namespace loamap::prep;

namespace {

// Boxes over and around `b`: random sizes from a metre to the whole, some with their sides on
// vertices of `ring` (where the clip's inside tests are equalities), some outside.
std::vector<std::array<double, 4>> boxesAround(const Ring &ring, const std::array<double, 4> &b,
                                               std::mt19937 &rng, int count) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::uniform_int_distribution<std::size_t> v(0, ring.size() - 1);
    std::vector<std::array<double, 4>> boxes;
    const double w = b[2] - b[0], h = b[3] - b[1];
    for (int i = 0; i < count; ++i) {
        const double size = std::exp(std::log(1.0) + u(rng) * std::log(std::max(w, h) + 1.0));
        double x = b[0] - 0.1 * w + u(rng) * 1.2 * w, y = b[1] - 0.1 * h + u(rng) * 1.2 * h;
        if (i % 4 == 0) x = ring[v(rng)].x, y = ring[v(rng)].y; // sides on vertices
        boxes.push_back({x, y, x + size * (0.3 + u(rng)), y + size * (0.3 + u(rng))});
        if (i % 7 == 0) boxes.back()[2] = ring[v(rng)].x, boxes.back()[0] = boxes.back()[2] - size;
    }
    return boxes;
}

// Every ring of `p` through cutToBox and through the clip over every vertex: the same bits;
// returns how many vertices the skipping left to clip, against all.
std::pair<std::size_t, std::size_t>
expectSameCuts(const Polygon &p, const std::vector<std::array<double, 4>> &boxes) {
    std::size_t clipped = 0, all = 0;
    for (const auto &box : boxes) {
        const Polygon cut = clip::cutToBox(p, box);
        const Ring outer = clip::detail::clipRingToBoxEveryVertex(p.outer, box);
        EXPECT_TRUE(cut.outer == outer)
            << "outer ring, box " << box[0] << " " << box[1] << " " << box[2] << " " << box[3];
        clipped += clip::detail::withoutFarRuns(p.outer, box).size(), all += p.outer.size();
        if (outer.empty()) continue;
        std::vector<Ring> holes;
        for (const Ring &h : p.holes)
            if (Ring r = clip::detail::clipRingToBoxEveryVertex(h, box); !r.empty())
                holes.push_back(std::move(r));
        EXPECT_TRUE(cut.holes == holes) << "holes, box " << box[0] << " " << box[1];
    }
    return {clipped, all};
}

} // namespace

TEST(ClipTest, CutToBoxSkipsFarRunsWithoutChangingABit) {
    std::mt19937 rng(7);
    // A ring of 6,000 vertices whose radius swings in and out 97 times, with noise: it crosses
    // every side of most boxes many times, and runs beyond one side start inside the others.
    Polygon star;
    std::uniform_real_distribution<double> noise(-0.05, 0.05);
    for (int i = 0; i < 6000; ++i) {
        const double t = 2.0 * M_PI * i / 6000.0;
        const double r = 1000.0 * (1.0 + 0.4 * std::sin(97.0 * t) + noise(rng));
        star.outer.push_back({5000.0 + r * std::cos(t), -3000.0 + r * std::sin(t)});
    }
    star.holes.push_back({{5000, -3000}, {5100, -3000}, {5100, -2900}, {5000, -2900}});
    const auto [clipped, all] =
        expectSameCuts(star, boxesAround(star.outer, bounds(star), rng, 400));
    EXPECT_LT(clipped, all / 3) << "most runs are far from a box";
    // The bundled cities' coarse cells (major roads only: large faces, hundreds to thousands
    // of vertices; Helsinki's extract has none that large).
    std::size_t large = 0;
    for (const char *name : {"monaco-latest.osm.pbf", "Helsinki.osm.pbf", "monaco.osm.pbf"}) {
        SCOPED_TRACE(name);
        auto data = readOsm(std::string(LOAMAP_TEST_DATA_DIR "/osm/") + name, Settings{});
        ASSERT_TRUE(data) << data.error().message;
        for (const Polygon &cell : computeCells(*data, 4, Settings{})) {
            if (cell.outer.size() < 128) continue; // withoutFarRuns keeps shorter rings
            ++large;
            expectSameCuts(cell, boxesAround(cell.outer, bounds(cell), rng, 60));
        }
    }
    EXPECT_GE(large, 4u);
}
