// SPDX-License-Identifier: MIT
// Line sharding: a rank other than 0 keeps the roads and areas of its own shards,
// and the lines its cell windows reach travel to it for that round (keepOwnLinework, lendLines;
// the windows go to the ranks, not to the nodes). The cells and the pack stay the one
// process's.
#include "SplitHarness.h"
#include "cells/cells.h"
#include "cells/windows.h"
#include "model/model.h"
#include "pipeline/pipeline.h"
#include "split/Split.h"
#include "split/WindowLines.h"

#include <loamap/pack/PackWriter.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

using namespace loamap;
using namespace loamap::prep;
using namespace loamap::splittest;

namespace {

// The straddling city with a wood across the lake (water is cut out of woods) and a budget
// that puts every threshold in windows.
SourceData cityWithWood() {
    SourceData d = straddlingCity();
    Area wood;
    wood.osmId = 9000001;
    wood.polygon = rect(610, 640, 1010, 820);
    wood.cls = AreaClass::Wood;
    wood.name = "Wood";
    d.areas.push_back(wood);
    return d;
}

Settings windowed(const SourceData &d) {
    Settings s = settings();
    std::size_t vertices = 0;
    for (const Road &r : d.roads)
        vertices += r.line.size();
    for (const Area &a : d.areas)
        vertices += a.polygon.outer.size();
    s.cellWindowVertices = std::uint32_t(vertices / 30);
    return s;
}

struct Held {
    std::vector<std::uint8_t> roads, areas; // 1: this rank holds the geometry
    std::vector<int> roadOwner, areaOwner;
    Split::HeldLines lines;
    std::vector<std::vector<Polygon>> cells;
};

Held heldOn(const SourceData &city, const Settings &s, const std::vector<int> &thresholds,
            const Split &split) {
    SourceData d = city;
    keepOwnShards(d, split);
    keepOwnLinework(d, s, split);
    Held h;
    const ShardGrid shards = shardsOf(d, split);
    for (std::size_t i = 0; i < d.roads.size(); ++i)
        h.roads.push_back(roadHeld(split, i)),
            h.roadOwner.push_back(shards.ownerOfPoint(roadSummary(d, split, i).pointM));
    for (std::size_t i = 0; i < d.areas.size(); ++i)
        h.areas.push_back(areaHeld(split, i)),
            h.areaOwner.push_back(shards.ownerOfPoint(areaSummary(d, split, i).pointM));
    h.cells = thresholdCells(d, thresholds, s, split, 1, nullptr);
    h.lines = split.heldLines();
    return h;
}

} // namespace

TEST(SplitTest, EachRankKeepsItsOwnLinesAndBorrowsWhatItsWindowsReach) {
    const SourceData city = cityWithWood();
    const Settings s = windowed(city);
    const std::vector<int> thresholds{1, 3, 4, 5, kMaxWeight + 1};
    for (const int w : {1, 3, 4, 5})
        ASSERT_GT(cellWindowLevel(city, w, s), 0) << "weight " << w << " is not in windows";
    const auto local = thresholdCells(city, thresholds, s, Split::local(), 1, nullptr);
    const std::size_t lines = city.roads.size() + city.areas.size();
    // Every rank a group of its own, a node of two beside a node of one, and one node of three:
    // the windows go to the ranks whatever the groups (RanksAsGroups).
    for (const std::vector<int> &groups :
         {std::vector<int>{}, std::vector<int>{0, 0, 1}, std::vector<int>{0, 0, 0}}) {
        const auto ranks = onRanks<Held>(
            3, [&](const Split &split) { return heldOn(city, s, thresholds, split); }, groups);
        for (std::size_t r = 0; r < ranks.size(); ++r) {
            const Held &h = ranks[r];
            ASSERT_EQ(h.cells.size(), local.size());
            for (std::size_t k = 0; k < local.size(); ++k)
                EXPECT_TRUE(samePolygons(h.cells[k], local[k]))
                    << "rank " << r << ", threshold " << thresholds[k];
            EXPECT_EQ(h.lines.lines, lines);
            // Rank 0 writes the road network and the labels: every line. Another keeps its own
            // (and the coastlines: none here) and borrows the rest its windows reach.
            std::size_t kept = 0;
            for (std::size_t i = 0; i < h.roads.size(); ++i) {
                kept += h.roads[i];
                const bool own = r == 0 || h.roadOwner[i] == int(r);
                EXPECT_EQ(bool(h.roads[i]), own) << "rank " << r << ", road " << i;
            }
            for (std::size_t i = 0; i < h.areas.size(); ++i) {
                kept += h.areas[i];
                if (r == 0 || h.areaOwner[i] == int(r)) {
                    EXPECT_TRUE(h.areas[i]) << "rank " << r << " lacks its area " << i;
                }
            }
            EXPECT_EQ(h.lines.kept, kept);
            if (r == 0) continue;
            EXPECT_LT(kept, lines) << "rank " << r;
            EXPECT_GT(h.lines.lentAtOnce, 0u) << "rank " << r << " borrowed nothing";
            EXPECT_LT(h.lines.lentAtOnce + kept, lines + 1);
        }
        // The lake is cut out of the wood on the wood's maker: it holds the lake.
        const std::size_t lake = 1, wood = city.areas.size() - 1;
        const int woodOwner = ranks[0].areaOwner[wood];
        EXPECT_TRUE(ranks[std::size_t(woodOwner)].areas[lake]);
        // The roads are spread over the ranks: each rank but 0 owns some.
        for (int r = 1; r < 3; ++r)
            EXPECT_GT(std::count(ranks[0].roadOwner.begin(), ranks[0].roadOwner.end(), r), 3);
    }
}

TEST(SplitTest, PacksWithLinesLentAreByteIdenticalAndLabelsComeFromRankZero) {
    const std::filesystem::path dir = std::filesystem::path(LOAMAP_TEST_OUTPUT_DIR) / "split";
    std::filesystem::create_directories(dir);
    const SourceData city = cityWithWood();
    Settings s = windowed(city);
    s.labels = true; // shaped on rank 0, its glyphs rasterized shared out
    auto packBytes = [&](const Split &split, const std::string &name) {
        return packBytesOnRank(city, s, split, (dir / name).string());
    };
    const std::vector<std::uint8_t> one = packBytes(Split::local(), "lines-one.loapack");
    ASSERT_GT(one.size(), 1000u);
    for (const std::vector<int> &groups :
         {std::vector<int>{}, std::vector<int>{0, 0, 1}, std::vector<int>{0, 0, 0}}) {
        const auto all = onRanks<std::vector<std::uint8_t>>(
            3,
            [&](const Split &split) {
                std::string name = "lines-g";
                for (const int g : groups)
                    name += std::to_string(g);
                return packBytes(split, name + ".loapack");
            },
            groups);
        EXPECT_TRUE(all[0] == one)
            << "groups " << groups.size() << ": the pack differs from one process's";
        EXPECT_EQ(all[1], std::vector<std::uint8_t>{1});
        EXPECT_EQ(all[2], std::vector<std::uint8_t>{1});
    }
}

TEST(SplitTest, ALineThatDoesNotArriveIsAnError) {
    const SourceData city = cityWithWood();
    const Settings s = windowed(city);
    // A road rank 1 owns, wanted by rank 2, lost on rank 1 (as a faulty rank would).
    const auto errors = errorsOnRanks(3, [&](const Split &split) {
        SourceData d = city;
        keepOwnShards(d, split);
        keepOwnLinework(d, s, split);
        const ShardGrid shards = shardsOf(d, split);
        std::uint32_t lost = 0;
        while (lost < d.roads.size() &&
               shards.ownerOfPoint(roadSummary(d, split, lost).pointM) != 1)
            ++lost;
        if (lost == d.roads.size()) throw std::runtime_error("no road of rank 1");
        if (split.rank() == 1)
            split.holding().roadsAway.emplace(lost, summaryOf(d.roads[lost])),
                d.roads[lost].line = {};
        std::vector<std::vector<std::uint32_t>> roadsOf(3), areasOf(3);
        roadsOf[2] = {lost};
        lendLines(d, roadsOf, areasOf, split);
    });
    EXPECT_EQ(errors[0], "");
    EXPECT_EQ(errors[1], "");
    EXPECT_NE(errors[2].find("did not arrive from the rank owning its shard"), std::string::npos)
        << errors[2];
}

TEST(SplitTest, AThresholdRedoneOverTheWholeExtentGetsEveryLineLentToItsGroup) {
    // The redo of a threshold whose window CGAL could not build: its group's ranks get every
    // line of it, and their cells over the whole extent are the one process's.
    const SourceData city = cityWithWood();
    const Settings s = windowed(city);
    for (const int w : {1, 4}) {
        const std::vector<Polygon> one = cellPiecesBeforeOpening(city, w, s);
        ASSERT_FALSE(one.empty());
        const auto ranks = onRanks<std::vector<Polygon>>(3, [&](const Split &split) {
            SourceData d = city;
            keepOwnShards(d, split);
            keepOwnLinework(d, s, split);
            const SourceData whole = lendThresholdLinework(d, w, 2, split);
            if (split.rank() != 2) return std::vector<Polygon>{};
            bool lent = false;
            for (std::size_t i = 0; i < d.roads.size(); ++i)
                lent = lent || (!roadHeld(split, i) && d.roads[i].weight >= w);
            if (!lent) throw std::runtime_error("rank 2 holds every road: nothing was lent");
            return cellPiecesBeforeOpening(whole, w, s);
        });
        EXPECT_TRUE(ranks[0].empty());
        EXPECT_TRUE(ranks[1].empty());
        EXPECT_TRUE(samePolygons(ranks[2], one)) << "weight " << w;
        // Without the lent lines the rank cannot cut them: an error, never other cells.
        const auto errors = onRanks<std::string>(3, [&](const Split &split) {
            SourceData d = city;
            keepOwnShards(d, split);
            keepOwnLinework(d, s, split);
            try {
                if (split.rank() == 2) cellPiecesBeforeOpening(d, w, s);
            } catch (const std::logic_error &e) {
                return std::string(e.what());
            }
            return std::string();
        });
        EXPECT_NE(errors[2].find("not held on this rank"), std::string::npos) << errors[2];
    }
}
