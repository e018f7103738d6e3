// SPDX-License-Identifier: MIT
// The sea from coastlines: synthetic coasts with known water sides, and the real
// sample's coast.
#include "features/sea.h"
#include "io/OsmReader.h"
#include "model/model.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace loamap::prep;

namespace {

SourceData boxWithCoast(std::vector<std::vector<glm::dvec2>> lines) {
    SourceData d;
    d.boundsM = {0, 0, 100, 100};
    for (auto &l : lines) {
        Road r;
        r.line = std::move(l);
        r.weight = kMaxWeight;
        r.styleClass = kCoastlineStyle;
        d.roads.push_back(std::move(r));
    }
    return d;
}

double totalArea(const std::vector<Polygon> &ps) {
    double a = 0.0;
    for (const Polygon &p : ps)
        a += area(p);
    return a;
}

bool covers(const std::vector<Polygon> &ps, glm::dvec2 q) {
    for (const Polygon &p : ps)
        if (contains(p, q)) return true;
    return false;
}

} // namespace

TEST(CoastTest, WaterLiesRightOfTheCoastline) {
    // Walking east, the right is south: the southern half is sea.
    auto sea = seaFromCoastline(boxWithCoast({{{-10, 50}, {40, 52}, {110, 50}}}));
    ASSERT_EQ(sea.size(), 1u);
    EXPECT_NEAR(totalArea(sea), 100.0 * 51.0, 100.0);
    EXPECT_TRUE(covers(sea, {50, 10}));
    EXPECT_FALSE(covers(sea, {50, 90}));
    // The same coast walked west: the northern half.
    auto north = seaFromCoastline(boxWithCoast({{{110, 50}, {40, 52}, {-10, 50}}}));
    ASSERT_EQ(north.size(), 1u);
    EXPECT_TRUE(covers(north, {50, 90}));
    EXPECT_FALSE(covers(north, {50, 10}));
}

TEST(CoastTest, CoastCutByTheExtractIsJoinedToTheNearestEdge) {
    // Two pieces that meet at (50, 50) and stop 6 m short of the west and east edges.
    auto sea = seaFromCoastline(boxWithCoast({{{50, 50}, {94, 50}}, {{6, 50}, {50, 50}}}));
    ASSERT_EQ(sea.size(), 1u);
    EXPECT_NEAR(totalArea(sea), 100.0 * 50.0, 100.0);
    EXPECT_TRUE(covers(sea, {3, 10})); // beside the join, too
    EXPECT_FALSE(covers(sea, {3, 90}));
}

TEST(CoastTest, AnIslandIsAHoleInTheSea) {
    // Land on the left: an island's ring runs counter-clockwise.
    auto sea = seaFromCoastline(
        boxWithCoast({{{-10, 80}, {110, 80}}, {{40, 20}, {60, 20}, {60, 40}, {40, 40}, {40, 20}}}));
    ASSERT_EQ(sea.size(), 1u);
    EXPECT_EQ(sea[0].holes.size(), 1u);
    EXPECT_NEAR(totalArea(sea), 100.0 * 80.0 - 400.0, 100.0);
    EXPECT_FALSE(covers(sea, {50, 30}));
    EXPECT_TRUE(covers(sea, {20, 30}));
}

TEST(CoastTest, NoCoastNoSea) {
    EXPECT_TRUE(seaFromCoastline(boxWithCoast({})).empty());
    SourceData d = boxWithCoast({});
    Road river;
    river.line = {{-10, 50}, {110, 50}};
    river.styleClass = 7; // a waterway is no coast
    d.roads.push_back(river);
    EXPECT_TRUE(seaFromCoastline(d).empty());
}

TEST(CoastTest, TheSampleCitysSeaIsEastOfItsCoast) {
    Settings s;
    auto data = readOsm(LOAMAP_TEST_DATA_DIR "/osm/monaco-latest.osm.pbf", s);
    ASSERT_TRUE(data) << data.error().message;
    SeaStats stats;
    auto sea = seaFromCoastline(*data, &stats);
    ASSERT_FALSE(sea.empty());
    const auto &b = data->boundsM;
    const double boxArea = (b[2] - b[0]) * (b[3] - b[1]);
    // Monaco's coast runs south-west to north-east: the south-east corner is open sea, the
    // north-west corner is France.
    EXPECT_TRUE(covers(sea, {b[2] - 20, b[1] + 20}));
    EXPECT_FALSE(covers(sea, {b[0] + 20, b[3] - 20}));
    EXPECT_GT(totalArea(sea), 0.2 * boxArea);
    EXPECT_LT(totalArea(sea), 0.6 * boxArea);
    EXPECT_EQ(stats.undecidedFaces, 0u);
    EXPECT_LT(stats.longestJoinM, 0.05 * std::min(b[2] - b[0], b[3] - b[1]));
}

// What lies at the edge: a water area over the east half of a 100 m box. The 128 samples run
// counter-clockwise from (x0, y0), 32 a side: the bottom side wet from its middle on, the east
// side all wet, the top side wet up to its middle, the west side dry.
TEST(CoastTest, TheEdgeSamplesSayWhereWaterMeetsTheBox) {
    SourceData d;
    d.boundsM = {0, 0, 100, 100};
    d.areas.push_back(
        {0, Polygon{{{50, -10}, {110, -10}, {110, 110}, {50, 110}}, {}}, AreaClass::Water, ""});
    d.areas.push_back({0, Polygon{{{-10, -10}, {50, -10}, {50, 110}, {-10, 110}}, {}},
                       AreaClass::Green, ""}); // not water
    const std::vector<std::uint8_t> e = edgeWater(d, 128);
    ASSERT_EQ(e.size(), 128u);
    for (int k = 0; k < 32; ++k) {
        EXPECT_EQ(e[std::size_t(k)], k >= 16 ? 1 : 0) << "bottom " << k;
        EXPECT_EQ(e[std::size_t(32 + k)], 1) << "east " << k;
        EXPECT_EQ(e[std::size_t(64 + k)], k < 16 ? 1 : 0) << "top " << k;
        EXPECT_EQ(e[std::size_t(96 + k)], 0) << "west " << k;
    }
}
