// SPDX-License-Identifier: MIT
// The pure parts of navigation focus: lens distance fields, the route on the ground and its
// turns, GeoJSON routes, and task-adaptive landmarks.
#include "landmarks/LandmarkTable.h"
#include "lens/LensField.h"
#include "route/RouteGeometry.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace loamap;

TEST(LensFieldTest, ShapesHaveExactSignedDistances) {
    GeneralizationLens c;
    c.centreM = {10.0, 0.0}, c.radiusM = 5.0;
    EXPECT_DOUBLE_EQ(shapeDistance(c, {10.0, 0.0}), -5.0);
    EXPECT_DOUBLE_EQ(shapeDistance(c, {20.0, 0.0}), 5.0);
    GeneralizationLens square;
    square.shape = LensShape::Polygon;
    square.pointsM = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    EXPECT_DOUBLE_EQ(shapeDistance(square, {5, 5}), -5.0);
    EXPECT_DOUBLE_EQ(shapeDistance(square, {13, 5}), 3.0);
    EXPECT_DOUBLE_EQ(shapeDistance(square, {13, 14}), 5.0);
    GeneralizationLens line;
    line.shape = LensShape::Polyline;
    line.pointsM = {{0, 0}, {100, 0}};
    line.radiusM = 40.0;
    EXPECT_DOUBLE_EQ(shapeDistance(line, {50, 10}), -30.0);
    EXPECT_DOUBLE_EQ(shapeDistance(line, {150, 0}), 10.0); // round end
    const auto b = shapeBounds(line);
    EXPECT_DOUBLE_EQ(b[0], -40.0);
    EXPECT_DOUBLE_EQ(b[3], 40.0);
}

TEST(LensFieldTest, TheFilteredFieldFollowsTheShapeWithoutAStaircase) {
    // An L-shaped route corridor: the bilinear field agrees with the exact distance to a
    // fraction of a texel on the edge, so the drawn edge has no steps (a mask of the same
    // texels would be off by up to half a texel, in steps). Off the edge the error is larger
    // only on the ridge inside the corner, where the distance has a kink.
    GeneralizationLens line;
    line.shape = LensShape::Polyline;
    line.pointsM = {{0, 0}, {800, 0}, {800, 600}};
    line.radiusM = 40.0;
    const LensField f = lensField(line, 200.0);
    const double texel = (f.rectM[2] - f.rectM[0]) / kLensFieldTexels;
    double onEdge = 0.0, nearEdge = 0.0;
    for (double x = -300; x <= 1100; x += 1.7)
        for (double y = -300; y <= 900; y += 1.3) {
            const double exact = shapeDistance(line, {x, y});
            const double error = std::abs(fieldDistance(f, {x, y}) - exact);
            // The inner corner of the buffer (760, 40) sits on the kink: it rounds by a
            // quarter texel there, within 3 texels of it.
            const bool kink = glm::distance(glm::dvec2(x, y), glm::dvec2(760.0, 40.0)) < 3 * texel;
            if (std::abs(exact) <= 1.0)
                (kink ? nearEdge : onEdge) = std::max(kink ? nearEdge : onEdge, error);
            if (std::abs(exact) <= 60.0) nearEdge = std::max(nearEdge, error);
        }
    EXPECT_LT(onEdge, 0.1 * texel) << "texel " << texel << " m";
    EXPECT_LT(nearEdge, 0.6 * texel) << "texel " << texel << " m";
    // Beyond the rectangle the field is never below its margin: no lens decision there.
    EXPECT_GE(fieldDistance(f, {5000.0, 0.0}), 200.0);
}

TEST(LensFieldTest, BadLensesNameTheProblem) {
    GeneralizationLens l;
    EXPECT_EQ(lensProblem(l, 2), "");
    l.loa = 2;
    EXPECT_NE(lensProblem(l, 2).find("LOA 2"), std::string::npos);
    l.loa = 0;
    l.radiusM = 0.0;
    EXPECT_NE(lensProblem(l, 2), "");
    l.radiusM = 10.0;
    l.softM = -1.0;
    EXPECT_NE(lensProblem(l, 2), "");
    l.softM = 0.0;
    l.shape = LensShape::Polyline;
    l.pointsM = {{0, 0}};
    EXPECT_NE(lensProblem(l, 2).find("at least 2"), std::string::npos);
    l.pointsM = {{0, 0}, {std::nan(""), 1}};
    EXPECT_NE(lensProblem(l, 2).find("finite"), std::string::npos);
}

TEST(RouteGeometryTest, TheRouteLiesOnTheGroundTheNodesGive) {
    pack::RoadNetwork n;
    n.nodesM = {{0, 0}, {100, 0}, {100, 100}};
    n.nodeHeightsM = {10.0f, 30.0f, 50.0f};
    const std::vector<glm::dvec2> pts = {{0, 0}, {100, 0}, {100, 100}};
    const auto line = routeOnGround(pts, n, 20.0);
    ASSERT_EQ(line.size(), 11u); // 5 + 5 segments of 20 m, plus the start
    EXPECT_NEAR(line.front().z, 10.0, 1e-6);
    EXPECT_NEAR(line[5].z, 30.0, 1e-6);
    EXPECT_NEAR(line.back().z, 50.0, 1e-6);
    for (std::size_t i = 1; i < line.size(); ++i) {
        EXPECT_LE(glm::distance(glm::dvec2(line[i]), glm::dvec2(line[i - 1])), 20.0 + 1e-9);
        EXPECT_GE(line[i].z, line[i - 1].z - 1e-9); // climbs all the way
    }
    n.nodeHeightsM.clear(); // no terrain: on z = 0
    for (const glm::dvec3 &p : routeOnGround(pts, n, 20.0))
        EXPECT_EQ(p.z, 0.0);
}

TEST(RouteGeometryTest, TurnsAreTheCornersNotTheCurves) {
    // An L with a gentle 20-degree bend on its first leg: ends + one corner.
    std::vector<glm::dvec2> pts = {{0, 0}, {200, 0}, {400, 70}, {600, 70}, {600, 300}};
    const auto turns = routeTurns(pts);
    ASSERT_EQ(turns.size(), 3u);
    EXPECT_EQ(turns[1], glm::dvec2(600, 70));
    EXPECT_NEAR(polylineLength(pts), 200 + std::hypot(200.0, 70.0) + 200 + 230, 1e-9);
    // A right angle drawn with several vertices within a few metres is one turn.
    pts = {{0, 0}, {100, 0}, {103, 1}, {105, 3}, {106, 6}, {106, 100}};
    EXPECT_EQ(routeTurns(pts).size(), 3u);
}

TEST(RouteGeometryTest, GeoJsonRoutesAndTheirErrors) {
    pack::Origin o{43.7384, 7.4246, 0.0, {-1000, -1000, 1000, 1000}};
    auto ok = routeFromGeoJson(
        R"({"type":"Feature","geometry":{"type":"LineString","coordinates":[[7.4246,43.7384],[7.4258,43.7393]]}})",
        o, "r.geojson");
    ASSERT_TRUE(ok) << ok.error().describe();
    ASSERT_EQ(ok->size(), 2u);
    EXPECT_NEAR((*ok)[0].x, 0.0, 1e-6);
    EXPECT_NEAR((*ok)[1].x, 96.6, 1.0); // 0.0012 deg of longitude at 43.74 N
    EXPECT_NEAR((*ok)[1].y, 100.0, 1.0);
    auto bare = routeFromGeoJson(
        R"({"type":"FeatureCollection","features":[{"type":"Feature","geometry":{"type":"Point","coordinates":[0,0]}},
            {"type":"Feature","geometry":{"type":"LineString","coordinates":[[7.4246,43.7384],[7.4250,43.7384,12]]}}]})",
        o, "c.geojson");
    ASSERT_TRUE(bare) << bare.error().describe();
    EXPECT_EQ(bare->size(), 2u);
    for (const auto &[text, words] : std::vector<std::pair<std::string, std::string>>{
             {"{not json", "not valid JSON"},
             {R"({"type":"Point","coordinates":[7.4,43.7]})", "no LineString"},
             {R"({"type":"LineString","coordinates":[[7.4246,43.7384]]})", "fewer than 2"},
             {R"({"type":"LineString","coordinates":[[7.4246,43.7384],["a",1]]})", "position 1"},
             {R"({"type":"LineString","coordinates":[[7.4246,43.7384],[7.4246,95]]})",
              "out of range"},
             {R"({"type":"LineString","coordinates":[[7.4246,43.7384],[7.6,43.7384]]})",
              "outside the pack"},
             {R"({"type":"LineString"})", "coordinates"}}) {
        auto r = routeFromGeoJson(text, o, "bad.geojson");
        ASSERT_FALSE(r) << text;
        EXPECT_NE(r.error().message.find(words), std::string::npos) << r.error().message;
        EXPECT_EQ(r.error().path, "bad.geojson");
    }
}

TEST(LandmarkTableTest, OverridesAndRouteTurnsShapeTheSelection) {
    std::vector<pack::Landmark> ls(3);
    for (std::size_t i = 0; i < 3; ++i) {
        ls[i].featureId = std::uint32_t(100 + i);
        ls[i].centroidM = {float(1000 * i), 0.0f};
        ls[i].radiusM = 10.0f;
        ls[i].weight = float(3 - i); // 0 heaviest
        ls[i].dStartM = 500.0f;
        ls[i].dEndM = 5000.0f;
    }
    const std::vector<float> ground = {1.0f, 2.0f, 3.0f};
    LandmarkOptions o;
    o.overrides = {{0, false, {}, {}, {}}, {1, true, 0.5f, 250.0f, 900.0f}};
    LandmarkTable t = taskLandmarks(ls, ground, o, {});
    ASSERT_EQ(t.landmarks.size(), 2u); // landmark 0 switched off
    EXPECT_EQ(t.landmarks[0].featureId, 101u);
    EXPECT_EQ(t.landmarks[0].weight, 0.5f);
    EXPECT_EQ(t.landmarks[0].dStartM, 250.0f);
    EXPECT_EQ(t.landmarks[0].dEndM, 900.0f);
    EXPECT_EQ(t.groundM, (std::vector<float>{2.0f, 3.0f}));
    // A turn 140 m from landmark 2 lifts it above the heavier landmark 1; one 200 m away
    // from landmark 1 does not lift it.
    o.overrides.clear();
    const std::vector<glm::dvec2> turns = {{2000.0, 140.0}, {1000.0, 205.0}};
    t = taskLandmarks(ls, ground, o, turns);
    ASSERT_EQ(t.landmarks.size(), 3u);
    EXPECT_GT(t.landmarks[2].weight, t.landmarks[0].weight);
    EXPECT_EQ(t.landmarks[1].weight, 2.0f);
    o.routeTurnBoostM = 0.0f; // off
    EXPECT_EQ(taskLandmarks(ls, ground, o, turns).landmarks[2].weight, 1.0f);
}
