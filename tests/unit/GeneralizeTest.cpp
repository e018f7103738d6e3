// SPDX-License-Identifier: MIT
// Synthetic cities with known answers for the preprocessor stages.
#include "generalize/generalize.h"

#include "cells/cells.h"
#include "cgal/Cgal.h"
#include "codec/TileCodec.h"
#include "geom/clip.h"
#include "io/OsmReader.h"
#include "io/OsmTags.h"
#include "landmarks/landmarks.h"
#include "model/model.h"
#include "pipeline/pipeline.h"

#include <loamap/pack/PackReader.h>
#include <loamap/pack/PackWriter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

using namespace loamap;
using namespace loamap::prep;

namespace {

Polygon rect(double x0, double y0, double x1, double y1) {
    Polygon p;
    p.outer = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    return p;
}

Building building(std::int64_t id, double x, double y, double size, double h) {
    Building b;
    b.osmId = id;
    b.setFootprint(rect(x, y, x + size, y + size));
    b.heightM = h;
    b.areaM2 = area(b.footprint());
    b.centroidM = centroid(b.footprint());
    return b;
}

// 3x3 blocks of 100 m between roads at 0, 100, 200, 300. The lines at 100 are secondary
// (weight 3), the lines at 200 residential (1), the frame primary (4). Every block holds
// four 20 m buildings of 10 m, except block (2,2) which stays empty and block (0,0) which
// has a 60 m tower in the middle.
SourceData grid() {
    SourceData d;
    d.boundsM = {0, 0, 300, 300};
    auto road = [&](glm::dvec2 a, glm::dvec2 b, int w) {
        Road r;
        r.line = {a, b};
        r.weight = w;
        r.styleClass = std::uint8_t(w);
        d.roads.push_back(r);
    };
    for (double v : {0.0, 300.0})
        road({v, -10}, {v, 310}, 4), road({-10, v}, {310, v}, 4);
    road({100, -10}, {100, 310}, 3), road({-10, 100}, {310, 100}, 3);
    road({200, -10}, {200, 310}, 1), road({-10, 200}, {310, 200}, 1);
    std::int64_t id = 1;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
            if (i == 2 && j == 2) continue;
            const double x = 100 * i, y = 100 * j;
            for (auto [ox, oy] : {std::pair{15.0, 15.0}, {65.0, 15.0}, {15.0, 65.0}, {65.0, 65.0}})
                d.buildings.push_back(building(id++, x + ox, y + oy, 20, 10));
        }
    d.buildings.push_back(building(1000, 42, 42, 16, 60)); // the tower in block (0,0)
    return d;
}

Settings settings() {
    Settings s;
    s.builtUpThreshold = 0.0; // whole-cell blocks unless a test turns the rule on
    s.allLoas = true;         // the hierarchy's mechanics: also the LOAs beyond the reach
    return s;
}

} // namespace

TEST(GeneralizeTest, GridGivesNineCellsAtLoa1) {
    const SourceData d = grid();
    const auto cells = computeCells(d, 1, settings());
    ASSERT_EQ(cells.size(), 9u);
    // Each cell is the 100 m block minus the half-widths of its bounding roads.
    for (const Polygon &c : cells) {
        EXPECT_GT(area(c), 75.0 * 75.0);
        EXPECT_LT(area(c), 95.0 * 95.0);
    }
}

TEST(GeneralizeTest, DroppingMinorRoadsMergesCells) {
    const SourceData d = grid();
    EXPECT_EQ(computeCells(d, 2, settings()).size(), 4u);              // residential lines gone
    EXPECT_EQ(computeCells(d, 4, settings()).size(), 1u);              // only the frame
    EXPECT_EQ(computeCells(d, kMaxWeight + 1, settings()).size(), 1u); // the whole area
}

TEST(GeneralizeTest, OpeningRemovesSlivers) {
    SourceData d = grid();
    Road r; // buffers [94,106] (secondary at 100) and [110,118] (residential at 114) leave a
            // 4 m sliver, thinner than 2r = 6 m
    r.line = {{114, -10}, {114, 310}};
    r.weight = 1;
    r.styleClass = 1;
    d.roads.push_back(r);
    Settings s = settings();
    s.openingRadiusM = 0.0;
    const auto withSlivers = computeCells(d, 1, s);
    s.openingRadiusM = 3.0;
    const auto opened = computeCells(d, 1, s);
    EXPECT_EQ(opened.size(), 9u);
    EXPECT_GT(withSlivers.size(), opened.size());
}

TEST(GeneralizeTest, AreaWeightedMeanHeight) {
    SourceData d;
    d.boundsM = {0, 0, 100, 100};
    d.buildings = {building(1, 10, 10, 10, 10), building(2, 40, 40, 10 * std::sqrt(3.0), 20)};
    const Generalization g = generalize(d, settings());
    ASSERT_FALSE(g.cellLoas.empty());
    const Cell &c = g.cellLoas[0].cells.at(0);
    EXPECT_NEAR(c.sumA, 400.0, 1e-6);                // D
    EXPECT_NEAR(c.sumHA, 100 * 10 + 300 * 20, 1e-6); // N
    EXPECT_NEAR(c.mean(), 17.5, 1e-9);
    EXPECT_NEAR(c.sigma(), std::sqrt(0.25 * 0.75) * 10.0, 1e-9);
}

TEST(GeneralizeTest, TallTowerBecomesLandmarkAndIsCutOut) {
    const SourceData d = grid();
    const Generalization g = generalize(d, settings());
    ASSERT_EQ(g.landmarks.size(), 1u);
    const Building &tower = d.buildings[g.landmarks[0].building];
    EXPECT_EQ(tower.osmId, 1000);
    // Removed from the aggregate: block (0,0) keeps the 10 m mean of its four buildings.
    const LoaLevel &loa1 = g.cellLoas[0];
    const Cell &c00 = loa1.cells.at(0);
    EXPECT_NEAR(c00.mean(), 10.0, 1e-9);
    // Cut out: the block shape no longer covers the tower footprint.
    double covered = 0.0;
    for (const Polygon &p : c00.shape)
        covered += clip::intersectionArea(p, tower.footprint());
    EXPECT_NEAR(covered, 0.0, 1e-6);
}

TEST(GeneralizeTest, EmptyCellIsNotFilled) {
    const Generalization g = generalize(grid(), settings());
    const LoaLevel &loa1 = g.cellLoas[0];
    ASSERT_EQ(loa1.cells.size(), 9u);
    const auto cells = computeCells(grid(), 1, settings());
    auto cellAt = [&](glm::dvec2 p) {
        for (std::size_t i = 0; i < cells.size(); ++i)
            if (glm::length(centroid(cells[i]) - p) < 10.0) return i;
        return cells.size();
    };
    ASSERT_LT(cellAt({250, 250}), 9u);
    EXPECT_TRUE(loa1.cells[cellAt({250, 250})].shape.empty()); // block (2,2) has no buildings
    EXPECT_FALSE(loa1.cells[cellAt({150, 250})].shape.empty());
}

TEST(GeneralizeTest, SparseCellBecomesClosingOfItsBuildings) {
    Settings s = settings();
    s.builtUpThreshold = 0.15; // four 20x20 buildings in a ~90x90 cell: ratio ~0.2 → dense
    s.closingRadiusM = 4.0;
    SourceData d;
    d.boundsM = {0, 0, 200, 200};
    d.buildings = {building(1, 20, 20, 10, 12), building(2, 35, 20, 10, 12)}; // 200 m2 in 40000 m2
    const Generalization g = generalize(d, s);
    const Cell &c = g.cellLoas[0].cells.at(0);
    EXPECT_TRUE(c.sparse);
    double a = 0.0;
    for (const Polygon &p : c.shape)
        a += area(p);
    // Closing bridges the 5 m gap (< 2r = 8 m): at most the 25 x 10 m hull, less the notches
    // that round joins leave at the gap's ends; far more than the two footprints (200 m2).
    EXPECT_GT(a, 230.0);
    EXPECT_LE(a, 250.5);
    // Block volume: 12 m over ~244 m2 against 12 m over 200 m2 of buildings, instead of
    // 12 m over the whole 40,000 m2 cell.
    EXPECT_LT(g.cellLoas[0].volumeErrorAfter, 0.3);
    EXPECT_GT(g.cellLoas[0].volumeErrorBefore, 100.0);
}

TEST(GeneralizeTest, LandmarkHierarchyVotingHandExample) {
    // Four corners of a square around a much more salient centre: every corner's Delaunay
    // neighbours include the centre, so only the centre is voted up; then it stands alone.
    SourceData d;
    d.boundsM = {0, 0, 400, 400};
    d.buildings = {building(1, 0, 0, 10, 20), building(2, 300, 0, 10, 21),
                   building(3, 0, 300, 10, 22), building(4, 300, 300, 10, 23),
                   building(5, 150, 150, 10, 90)};
    std::vector<LandmarkInfo> lms(5);
    for (std::size_t i = 0; i < 5; ++i)
        lms[i].building = i, lms[i].record = d.buildings[i].record(),
        lms[i].weight = d.buildings[i].heightM;
    buildLandmarkHierarchy(lms, Settings{});
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_EQ(lms[i].level, 0u) << i;
    EXPECT_EQ(lms[4].level, 1u);
    // Visibility: d_end from the weight class raised by the level, d_start < d_end.
    EXPECT_EQ(lms[0].dEndM, 2000.0);
    EXPECT_EQ(lms[4].dEndM, 5000.0);
    for (const auto &l : lms)
        EXPECT_LT(l.dStartM, l.dEndM);
    // d_start: 90 m (taller than its 10 m footprint is wide) keeps 48 px on a 1080 px, 45 deg
    // view up to 90*1080/(2 tan(22.5) 48).
    EXPECT_NEAR(lms[4].dStartM,
                std::min(90.0 * 1080.0 / (2.0 * std::tan(glm::radians(22.5)) * 48.0), 0.9 * 5000.0),
                1e-6);
}

TEST(GeneralizeTest, HeightParsing) {
    EXPECT_EQ(parseHeightM("12"), 12.0);
    EXPECT_EQ(parseHeightM("12 m"), 12.0);
    EXPECT_EQ(parseHeightM("12.5m"), 12.5);
    EXPECT_NEAR(*parseHeightM("40'"), 12.192, 1e-9);
    EXPECT_NEAR(*parseHeightM("10'6\""), 3.2004, 1e-9);
    EXPECT_NEAR(*parseHeightM("30 ft"), 9.144, 1e-9);
    EXPECT_FALSE(parseHeightM("tall"));
    EXPECT_FALSE(parseHeightM("-3"));
}

TEST(GeneralizeTest, GridPackRoundTripsThroughTheRuntimeReader) {
    auto built = buildPackFromData(grid(), settings(), {});
    ASSERT_TRUE(built) << built.error().describe();
    auto bytes = pack::serializePack(built->manifest, built->blobs);
    ASSERT_TRUE(bytes);
    auto reader = pack::PackReader::fromBytes(*bytes);
    ASSERT_TRUE(reader) << reader.error().describe();
    const auto &m = reader->manifest();
    // LOA0 buildings, LOA1 (w>=1), LOA2 (w>=3), LOA3 (w>=4), whole area.
    ASSERT_EQ(m.loas.size(), 5u);
    EXPECT_EQ(m.loas[0].itemCount, 33u);
    EXPECT_EQ(m.loas[1].itemCount, 8u);
    EXPECT_EQ(m.loas[2].itemCount, 4u);
    EXPECT_EQ(m.loas[3].itemCount, 1u);
    std::size_t triangles = 0;
    for (std::size_t t = 0; t < m.tiles.size(); ++t) {
        auto blob = reader->tileBlob(t);
        ASSERT_TRUE(blob);
        auto tile = decodeTile(*blob);
        ASSERT_TRUE(tile) << tile.error().message;
        triangles += tile->indices.size() / 3;
        std::set<std::uint32_t> ids;
        for (const auto &f : m.features)
            ids.insert(f.id);
        for (std::uint32_t id : tile->featureIds)
            ASSERT_TRUE(ids.count(id)) << id;
    }
    EXPECT_GT(triangles, 0u);
    // Every LOA1 block generalizes to an LOA2 block.
    for (const auto &f : m.features)
        if (f.kind == pack::FeatureKind::Block && f.loa == 1) {
            EXPECT_NE(f.generalizesTo, 0u);
        }
}

TEST(GeneralizeTest, ArrangementFacesGiveTheSameCellsAsTheDirectDifference) {
    // The cells are the arrangement's bounded faces minus the buffers; computing the
    // difference in one pass must give the same pieces.
    SourceData d = grid();
    Area park;
    park.cls = AreaClass::Green;
    park.polygon = rect(120, 120, 180, 180); // an open area inside block (1,1)
    d.areas.push_back(park);
    for (int w : {1, 3, 4}) {
        Settings a = settings(), b = settings();
        a.cellsFromArrangement = true;
        b.cellsFromArrangement = false;
        const auto ca = computeCells(d, w, a), cb = computeCells(d, w, b);
        ASSERT_EQ(ca.size(), cb.size()) << w;
        double areaA = 0, areaB = 0;
        for (const auto &p : ca)
            areaA += area(p);
        for (const auto &p : cb)
            areaB += area(p);
        EXPECT_NEAR(areaA, areaB, 1e-6 * areaB) << w;
    }
    EXPECT_EQ(computeCells(d, 1, settings()).size(), 9u); // the park is a hole, not a new cell
}

// The CGAL door never lets a bad coordinate reach CGAL (its predicates trap on NaN: SIGFPE)
// and names what it was working on; degenerate but finite input triangulates without a crash.
TEST(CgalDoorTest, NonFiniteInputIsAnErrorNamingTheFeature) {
    const double nan = std::numeric_limits<double>::quiet_NaN(),
                 inf = std::numeric_limits<double>::infinity();
    Polygon p;
    p.outer = {{0, 0}, {nan, 0}, {1, 1}, {0, 1}};
    auto t = cgal::triangulate(p, "feature 7");
    ASSERT_FALSE(t);
    EXPECT_EQ(t.error().message, "feature 7: non-finite coordinate");
    p.outer = {{0, 0}, {1, 0}, {1, 1}};
    p.holes = {{{0.2, 0.1}, {inf, 0.1}, {0.3, 0.2}}};
    EXPECT_FALSE(cgal::triangulate(p, "hole"));
    EXPECT_FALSE(cgal::arrangementFaces({{{0, 0}, {nan, 1}}}, {0, 0, 10, 10}, "cells"));
    EXPECT_FALSE(cgal::delaunayNeighbours({{0, 0}, {1, inf}}, "landmarks"));
    // Degenerate, finite: collinear, repeated and zero-area rings.
    Polygon line;
    line.outer = {{0, 0}, {1, 1}, {2, 2}, {1, 1}};
    auto lt = cgal::triangulate(line, "collinear");
    ASSERT_TRUE(lt);
    EXPECT_TRUE(lt->empty());
    auto d = cgal::delaunayNeighbours({{0, 0}, {0, 0}, {0, 0}}, "same point");
    ASSERT_TRUE(d);
    EXPECT_EQ(d->size(), 3u);
    auto collinear =
        cgal::delaunayNeighbours({{0, 0}, {1, 1}, {2, 2}, {3, 3}}, "collinear landmarks");
    ASSERT_TRUE(collinear);
    EXPECT_EQ((*collinear)[1],
              (std::vector<std::uint32_t>{0, 2})); // a chain: each sees its neighbours
}

// LOA ranges from the data. LOA0 hands over where the median building (20 m) shrinks
// to legiblePx on the reference view, LOA1 where its typical cell (85..95 m) does; each LOA
// lasts at least a factor 1.5; --loa-ranges wins.
TEST(GeneralizeTest, LoaRangesComeFromTheTypicalBuildingAndCell) {
    const SourceData d = grid();
    Settings s = settings();
    const double perM =
        s.viewHeightPx / (2.0 * std::tan(0.5 * s.fovYDeg * M_PI / 180.0) * s.loaLegiblePx);
    const Generalization g = generalize(d, s);
    ASSERT_EQ(g.scale.count(), g.cellLoas.size() + 1);
    EXPECT_EQ(g.scale.edgesM[0], 0.0);
    EXPECT_NEAR(g.scale.edgesM[1], 20.0 * perM, 1.0);
    EXPECT_GT(g.scale.edgesM[2], 80.0 * perM);
    EXPECT_LT(g.scale.edgesM[2], 95.0 * perM);
    for (std::size_t k = 2; k < g.scale.count(); ++k)
        EXPECT_GE(g.scale.edgesM[k], 1.5 * g.scale.edgesM[k - 1] - 1e-9) << k;
    // A stricter legibility (twice the pixels) hands over at half the distance.
    Settings strict = s;
    strict.loaLegiblePx = 2.0 * s.loaLegiblePx;
    EXPECT_NEAR(generalize(d, strict).scale.edgesM[1], 0.5 * g.scale.edgesM[1], 1.0);
    // The pack's LOA records carry these ranges.
    auto built = buildPackFromData(d, s, {});
    ASSERT_TRUE(built);
    EXPECT_NEAR(built->manifest.loas[1].rangeM[1], g.scale.edgesM[1], 0.5);
    EXPECT_NEAR(built->manifest.loas[1].rangeM[3], g.scale.edgesM[2], 0.5);
    Settings fixed = s;
    fixed.loaEdgesM = {100.0, 300.0};
    const LoaScale f = generalize(d, fixed).scale;
    EXPECT_EQ(f.edgesM[1], 100.0);
    EXPECT_EQ(f.edgesM[2], 300.0);
    if (f.count() > 3) {
        EXPECT_NEAR(f.edgesM[3], 660.0, 1e-9);
    }
}

// A sparse cell's closing is made in groups whose closings cannot meet: boxes within 4r (a
// mitred dilation reaches 2r) join, a chain of them too; farther ones stay apart.
TEST(GeneralizeTest, ClosingGroupsJoinWhatCanMeetAndNothingElse) {
    const double r = 8.0; // 4r = 32 m
    const std::vector<std::array<double, 4>> boxes{
        {0, 0, 10, 10},    // 0
        {75, 0, 85, 10},   // 2: 35 m right of 1
        {30, 20, 40, 30},  // 1: 20 m right of 0 (and 10 m up)
        {200, 0, 210, 10}, // 3: far
        {40, 60, 50, 70},  // 4: 30 m above 1
    };
    const auto groups = clip::closingGroups(boxes, r);
    ASSERT_EQ(groups.size(), 3u);
    EXPECT_EQ(groups[0], (std::vector<std::size_t>{0, 2, 4}));
    EXPECT_EQ(groups[1], (std::vector<std::size_t>{1}));
    EXPECT_EQ(groups[2], (std::vector<std::size_t>{3}));
    EXPECT_TRUE(clip::closingGroups({}, r).empty());
}

// On real footprints the groups' closings are the closing of all, area for area, and there
// are many of them (what makes a sparse cell of thousands of footprints cheap to close and
// possible to share out).
TEST(GeneralizeTest, ClosingInGroupsIsTheClosingOfAll) {
    auto data = readOsm(LOAMAP_TEST_DATA_DIR "/osm/monaco-latest.osm.pbf", Settings{});
    ASSERT_TRUE(data) << data.error().message;
    ASSERT_GT(data->buildings.size(), 1000u);
    // The buildings of the western third: one dense, irregular patch.
    double x0 = 1e300, x1 = -1e300;
    for (const Building &b : data->buildings)
        x0 = std::min(x0, b.centroidM.x), x1 = std::max(x1, b.centroidM.x);
    std::vector<Polygon> footprints;
    std::vector<std::array<double, 4>> boxes;
    for (const Building &b : data->buildings)
        if (b.centroidM.x < x0 + (x1 - x0) / 3.0) {
            footprints.push_back(b.footprint());
            boxes.push_back(bounds(b.footprint()));
        }
    ASSERT_GT(footprints.size(), 300u);
    auto areaOf = [](const std::vector<Polygon> &ps) {
        double a = 0.0;
        for (const Polygon &p : ps)
            a += area(p);
        return a;
    };
    for (const double r : {4.0, 8.0}) { // LOA1 closes with 8 m
        const auto groups = clip::closingGroups(boxes, r);
        EXPECT_GT(groups.size(), 1u) << "r " << r;
        std::size_t members = 0;
        double inGroups = 0.0;
        std::size_t polygons = 0;
        for (const auto &group : groups) {
            std::vector<Polygon> some;
            for (const std::size_t i : group)
                some.push_back(footprints[i]);
            members += group.size();
            const auto closed = clip::closing(some, r);
            inGroups += areaOf(closed);
            polygons += closed.size();
        }
        EXPECT_EQ(members, footprints.size());
        const auto all = clip::closing(footprints, r);
        EXPECT_NEAR(inGroups, areaOf(all), 1e-6 * areaOf(all)) << "r " << r;
        EXPECT_EQ(polygons, all.size()) << "r " << r;
    }
}
