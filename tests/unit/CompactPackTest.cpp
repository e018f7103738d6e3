// SPDX-License-Identifier: MIT
// The pack's compact geometry: LOAMAP_prisms round trips (prisms, road lines, casings), each
// item stored once, areas clipped to the extent, coarser LOAs holding fewer triangles, on
// synthetic shapes and on both bundled cities (© OpenStreetMap contributors, ODbL).
#include "codec/TileCodec.h"
#include "io/OsmReader.h"
#include "io/Readers.h"
#include "pipeline/pipeline.h"
#include "tiles/codec/MeshEncoders.h"

#include <loamap/pack/EarClip.h>
#include <loamap/pack/PackReader.h>
#include <loamap/pack/PackWriter.h>
#include <loamap/pack/WoodCanopy.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <tuple>

using namespace loamap;
using namespace loamap::prep;

namespace {

double triangleArea(const TileMesh &m, std::size_t t, bool up) {
    const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                    c = m.positions[m.indices[t + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    return 0.5 * double(up ? n.z : -n.z);
}

// Area of the faces whose normal points up (caps) and down (bottoms), signed by winding.
std::pair<double, double> capAreas(const TileMesh &m) {
    double up = 0.0, down = 0.0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const float nz = m.normals[m.indices[t]].z;
        if (nz > 0.5f) up += triangleArea(m, t, true);
        if (nz < -0.5f) down += triangleArea(m, t, false);
    }
    return {up, down};
}

TileMesh roundTrip(const std::vector<const ItemMesh *> &items) {
    auto enc = encodePrisms(items, 0.05, 0.01);
    EXPECT_TRUE(enc);
    auto glb = writeTileGlb(*enc);
    EXPECT_TRUE(glb);
    auto mesh = decodeTile(*glb);
    EXPECT_TRUE(mesh) << mesh.error().message;
    EXPECT_EQ(mesh->indices.size() / 3, enc->triangles);
    return *mesh;
}

struct City {
    BuiltPack pack;
    std::vector<TileMesh> tiles;
};

const City &city(const std::string &file) {
    static std::map<std::string, City> cache;
    if (auto it = cache.find(file); it != cache.end()) return it->second;
    City c;
    auto d = readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/" + file, Settings{});
    EXPECT_TRUE(d);
    auto b = buildPackFromData(*d, Settings{}, {});
    EXPECT_TRUE(b);
    c.pack = std::move(*b);
    for (const auto &blob : c.pack.blobs)
        c.tiles.push_back(*decodeTile(blob));
    return cache.emplace(file, std::move(c)).first->second;
}

} // namespace

TEST(CompactPackTest, PrismsRoundTripCapsWallsBottomsAndCourtyards) {
    ItemMesh convex, concave, courtyard, floating;
    convex.featureId = 1, concave.featureId = 2, courtyard.featureId = 3, floating.featureId = 4;
    extrude(convex, Polygon{{{0, 0}, {10, 0}, {10, 8}, {0, 8}}, {}}, 0.0f, 12.0f);
    extrude(concave, Polygon{{{20, 0}, {50, 0}, {50, 10}, {30, 10}, {30, 30}, {20, 30}}, {}}, 0.0f,
            9.0f);
    extrude(
        courtyard,
        Polygon{{{60, 0}, {90, 0}, {90, 30}, {60, 30}}, {{{70, 10}, {70, 20}, {80, 20}, {80, 10}}}},
        0.0f, 15.0f);
    extrude(floating, Polygon{{{0, 40}, {10, 40}, {10, 50}, {0, 50}}, {}}, 5.0f, 20.0f, true);
    const TileMesh m = roundTrip({&convex, &concave, &courtyard, &floating});
    const auto [up, down] = capAreas(m);
    EXPECT_NEAR(up, 80.0 + 500.0 + 800.0 + 100.0, 1e-3); // every cap counter-clockwise, once
    EXPECT_NEAR(down, 100.0, 1e-3);                      // the floating one's bottom
    // Walls: 4 + 6 + 8 + 4 edges, two triangles each, all normals horizontal and unit.
    std::size_t walls = 0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::vec3 n = m.normals[m.indices[t]];
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
        walls += std::abs(n.z) < 1e-6f ? 1 : 0;
    }
    EXPECT_EQ(walls, 2u * (4 + 6 + 8 + 4));
    float top = 0.0f, bottom = 100.0f;
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        if (m.featureIds[i] == 4)
            top = std::max(top, m.positions[i].z), bottom = std::min(bottom, m.positions[i].z);
    EXPECT_FLOAT_EQ(top, 20.0f);
    EXPECT_FLOAT_EQ(bottom, 5.0f);
}

// A road's casing is derived on load: the fill offset outward by 1 m, mitred, 0.25 m lower,
// with feature id + 1; a 10 x 4 m fill gives a 12 x 6 m casing.
TEST(CompactPackTest, RoadCasingIsDerivedFromItsFill) {
    ItemMesh fill;
    fill.featureId = 10;
    flat(fill, Polygon{{{0, 0}, {10, 0}, {10, 4}, {0, 4}}, {}}, 0.5f);
    fill.geo().prisms[0].outlined = true;
    const TileMesh m = roundTrip({&fill});
    double fillArea = 0.0, casingArea = 0.0;
    float casingZ = 0.0f;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const std::uint32_t id = m.featureIds[m.indices[t]];
        (id == 10 ? fillArea : casingArea) += triangleArea(m, t, true);
        if (id == 11) casingZ = m.positions[m.indices[t]].z;
    }
    EXPECT_NEAR(fillArea, 40.0, 1e-3);
    EXPECT_NEAR(casingArea, 72.0, 1e-3);
    EXPECT_FLOAT_EQ(casingZ, 0.25f);
}

// A road inside the extent is stored as its centre line and widened on load
// (pack::roadRibbon): quads, a round join on the outer side of each turn, round caps, every
// triangle counter-clockwise; the casing 1 m wider, 0.25 m lower, feature id + 1. An L of two
// 20 m legs, 3 m half width: 2 w (20 + 20) + pi w^2 (the caps) + pi w^2 / 4 (the join), less
// what the chords cut off (at most the arcs' length times the 5 cm tolerance).
TEST(CompactPackTest, RoadLinesAreWidenedOnLoad) {
    ItemMesh road, cut;
    road.featureId = 20, cut.featureId = 30;
    ribbon(road, CutLine{{{0, 0}, {20, 0}, {20, 20}}}, 3.0f, 0.05f, 0.5f, true);
    ribbon(cut, CutLine{{{0, 50}, {20, 50}}, true, true}, 3.0f, 0.05f, 0.5f, false);
    const TileMesh m = roundTrip({&road, &cut});
    std::map<std::uint32_t, double> area;
    std::map<std::uint32_t, float> z;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const std::uint32_t id = m.featureIds[m.indices[t]];
        const double a = triangleArea(m, t, true);
        EXPECT_GT(a, 0.0) << "triangle " << t / 3 << " of feature " << id;
        area[id] += a;
        z[id] = m.positions[m.indices[t]].z;
    }
    const double pi = 3.14159265358979;
    auto expected = [&](double w) { return 2.0 * w * 40.0 + 1.25 * pi * w * w; };
    EXPECT_NEAR(area[20], expected(3.0), 0.05 * 1.25 * 2.0 * pi * 3.0);
    EXPECT_LT(area[20], expected(3.0));
    EXPECT_NEAR(area[21], expected(4.0), 0.05 * 1.25 * 2.0 * pi * 4.0);
    EXPECT_FLOAT_EQ(z[20], 0.5f);
    EXPECT_FLOAT_EQ(z[21], 0.25f);
    EXPECT_NEAR(area[30], 2.0 * 3.0 * 20.0, 1e-3); // both ends cut: no caps, no casing
    EXPECT_EQ(area.count(31), 0u);
    // The preprocessor's own triangles (for the mesh codecs) are as many as the decoder's.
    std::map<std::uint32_t, std::size_t> triangles;
    for (std::size_t t = 0; t < m.indices.size(); t += 3)
        ++triangles[m.featureIds[m.indices[t]]];
    EXPECT_EQ(triangles[20], road.geo().indices.size() / 3);
    EXPECT_EQ(triangles[30], cut.geo().indices.size() / 3);
}

TEST(CompactPackTest, CorruptPrismStreamsAreRejected) {
    ItemMesh a;
    a.featureId = 7;
    extrude(a, Polygon{{{0, 0}, {10, 0}, {10, 10}, {5, 4}, {0, 10}}, {}}, 0.0f, 10.0f);
    ItemMesh road;
    road.featureId = 9;
    ribbon(road, CutLine{{{0, 20}, {30, 20}, {30, 40}}}, 4.0f, 0.05f, 0.5f, true);
    auto enc = encodePrisms({&a, &road}, 0.05, 0.01);
    ASSERT_TRUE(enc);
    auto glb = *writeTileGlb(*enc);
    // Cut anywhere: an error, never a crash.
    for (std::size_t n = 0; n < glb.size(); n += 7)
        EXPECT_FALSE(decodeTile(std::span(glb).first(n))) << n;
    EXPECT_FALSE(
        decodePrismStream(std::vector<std::uint8_t>{0x01, 0x01, 0x05})); // 5 items, 0 bytes
    EXPECT_FALSE(decodePrismStream(std::vector<std::uint8_t>{0x00, 0x01, 0x00})); // zero quantum
    // Deltas near 2^63 (a fuzz finding: the running sums overflowed): rejected, no overflow.
    // Header (quanta 1 um, one item, 6 structure bytes, 30 x bytes), then one prism item (id 1,
    // type 0, base 0, rise 0, one ring of 3) whose x and y deltas are all about 2^62.
    const std::vector<std::uint8_t> big = {0xFE, 0xFF, 0xFF, 0xFF, 0xFF,
                                           0xFF, 0xFF, 0xFF, 0xFF, 0x01};
    std::vector<std::uint8_t> huge = {0x01, 0x01, 0x01, 0x06, 30,  0x02,
                                      0x00, 0x00, 0x00, 0x01, 0x03};
    for (int k = 0; k < 6; ++k)
        huge.insert(huge.end(), big.begin(), big.end());
    auto r = decodePrismStream(huge);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("vertex out of range"), std::string::npos)
        << r.error().message;
    std::vector<std::uint8_t> hugeId = {0x01, 0x01, 0x01, 11, 0x00};
    hugeId.insert(hugeId.end(), big.begin(), big.end());
    hugeId.push_back(0x00);
    r = decodePrismStream(hugeId);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("24-bit"), std::string::npos) << r.error().message;
}

TEST(CompactPackTest, EveryItemIsStoredOnceAndLoasGetCheaper) {
    for (const char *file : {"monaco-latest.osm.pbf", "Helsinki.osm.pbf"}) {
        const City &c = city(file);
        const pack::Manifest &m = c.pack.manifest;
        // A feature's geometry lives in exactly one tile, whose span is the feature's.
        std::map<std::uint32_t, std::size_t> tileOf;
        std::map<std::uint32_t, const pack::Feature *> byId;
        for (const auto &f : m.features)
            byId[f.id] = &f;
        for (std::size_t t = 0; t < c.tiles.size(); ++t) {
            std::set<std::uint32_t> ids(c.tiles[t].featureIds.begin(), c.tiles[t].featureIds.end());
            for (std::uint32_t id : ids) {
                EXPECT_TRUE(tileOf.emplace(id, t).second) << file << ": feature " << id << " twice";
                const pack::Feature &f = *byId.at(id);
                EXPECT_EQ(f.loa, m.tiles[t].loa) << file << " feature " << id;
                EXPECT_EQ(f.lastLoa, m.tiles[t].lastLoa) << file << " feature " << id;
            }
        }
        // Triangles drawn per LOA: fewer at each coarser LOA, LOA2 and up <= half of LOA0.
        const auto &per = c.pack.report.perLoa;
        ASSERT_EQ(per.size(), m.loas.size());
        ASSERT_GE(per.size(), 2u);
        for (std::size_t k = 1; k < per.size(); ++k)
            EXPECT_LT(per[k].triangles, per[k - 1].triangles) << file << " LOA" << k;
        for (std::size_t k = 2; k < per.size(); ++k)
            EXPECT_LE(per[k].triangles, per[0].triangles / 2) << file << " LOA" << k;
        // Versions of one road chain without gaps or overlaps, flagged at their joins.
        std::map<std::pair<std::int64_t, std::uint8_t>, std::vector<const pack::Feature *>> roads;
        for (const auto &f : m.features)
            if (f.kind == pack::FeatureKind::Road) roads[{f.osmId, f.styleClass}].push_back(&f);
        std::size_t chained = 0;
        for (const auto &[key, vs] : roads) {
            bool split = false;
            for (std::size_t i = 1; i < vs.size(); ++i)
                if (vs[i]->loa == vs[i - 1]->lastLoa + 1) {
                    split = true;
                    EXPECT_TRUE(vs[i - 1]->flags & pack::kFeatureFlagCoarserVersion);
                    EXPECT_TRUE(vs[i]->flags & pack::kFeatureFlagFinerVersion);
                }
            chained += split ? 1 : 0;
        }
        EXPECT_GT(chained, 0u) << file << ": no road got a simpler version";
        // Nothing hangs off the pack's extent (areas and roads are clipped to it; a road's
        // derived casing may reach its 1 m width beyond).
        const auto &ob = m.origin.boundsM;
        const double slack = pack::kPrismOutlineWidthM + 0.1;
        for (const auto &t : m.tiles) {
            EXPECT_GE(t.boundsM[0], ob[0] - slack) << file;
            EXPECT_GE(t.boundsM[1], ob[1] - slack) << file;
            EXPECT_LE(t.boundsM[3], ob[2] + slack) << file;
            EXPECT_LE(t.boundsM[4], ob[3] + slack) << file;
        }
    }
}

TEST(CompactPackTest, LargeAreasAreClippedAndSmallOnesLeaveCoarseLoas) {
    SourceData d;
    d.boundsM = {0, 0, 400, 400};
    for (int i = 0; i < 40; ++i) { // a few buildings so that there are several LOAs
        Building b;
        b.osmId = i + 1;
        const double x = 20 + (i % 8) * 45, y = 20 + (i / 8) * 70;
        b.setFootprint({{{x, y}, {x + 20, y}, {x + 20, y + 30}, {x, y + 30}}, {}});
        b.heightM = 10 + i % 5;
        b.areaM2 = area(b.footprint());
        b.centroidM = centroid(b.footprint());
        d.buildings.push_back(b);
    }
    Area forest; // a relation ten times the extent
    forest.osmId = -1;
    forest.cls = AreaClass::Wood;
    forest.polygon.outer = {{-2000, -2000}, {2400, -2000}, {2400, 2400}, {-2000, 2400}};
    Area pond; // 1 x 1 m: under 4 x 4 pixels from LOA1 on
    pond.osmId = 2;
    pond.cls = AreaClass::Water;
    pond.polygon.outer = {{200, 390}, {201, 390}, {201, 391}, {200, 391}};
    d.areas = {forest, pond};
    auto b = buildPackFromData(d, Settings{}, {});
    ASSERT_TRUE(b);
    for (const auto &f : b->manifest.features) {
        if (f.kind == pack::FeatureKind::Wood || f.kind == pack::FeatureKind::Green) {
            EXPECT_GE(f.boundsM[0], -0.1f);
            EXPECT_LE(f.boundsM[2], 400.1f);
        }
        if (f.kind == pack::FeatureKind::Water) {
            EXPECT_LT(f.lastLoa, b->manifest.loas.size() - 1);
        }
    }
}

// Woods are fuzzy volumes (12 m) on the near LOAs and flat far, on the sample city's forests.
TEST(CompactPackTest, WoodsTurnFlatOnFarLoas) {
    const City &c = city("monaco-latest.osm.pbf");
    // Per wood: its versions' (first LOA, height): fuzzy (12 m) first, flat (0) beyond. A
    // small wood may leave before its flat LOAs; the larger ones flatten.
    std::map<std::int64_t, std::map<int, float>> versions;
    for (const auto &f : c.pack.manifest.features)
        if (f.kind == pack::FeatureKind::Wood) versions[f.osmId][f.loa] = f.heightM;
    ASSERT_FALSE(versions.empty());
    int flattened = 0;
    for (const auto &[id, vs] : versions) {
        bool flat = false;
        for (const auto &[loa, h] : vs) {
            EXPECT_TRUE(h == 0.0f || h == 12.0f) << "wood " << id;
            EXPECT_FALSE(flat && h != 0.0f) << "wood " << id << " fuzzy again at LOA" << loa;
            flat = flat || h == 0.0f;
        }
        EXPECT_EQ(vs.begin()->second, 12.0f) << "wood " << id << " is flat at its finest LOA";
        flattened += flat;
    }
    EXPECT_GT(flattened, 0);
}

// Thesis 3.8.2: a wood is decoded as a canopy over inserted interior points with
// perturbed heights and an outline with inserted, outward-jittered points; deterministic, no
// cracks (its canopy covers the footprint once) and no folded triangles.
TEST(CompactPackTest, WoodsGetAJitteredOutlineAndABumpyCanopy) {
    ItemMesh wood;
    wood.featureId = 7;
    const Polygon p{{{0, 0}, {200, 0}, {200, 120}, {0, 120}},
                    {{{80, 40}, {80, 80}, {120, 80}, {120, 40}}}};
    extrude(wood, p, 0.0f, 10.0f);
    wood.geo().prisms.back().flags |= pack::kPrismFuzzy;
    const TileMesh m = roundTrip({&wood}); // also checks the writer's triangle count
    EXPECT_EQ(roundTrip({&wood}).positions, m.positions) << "not deterministic";
    const float spacing = pack::canopySpacingM(200.0f * 120.0f);
    double canopy = 0.0;
    std::set<std::pair<float, float>> interior;
    float zMin = 1e9f, zMax = -1e9f, jitter = 0.0f;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                        c = m.positions[m.indices[t + 2]];
        const float up = 0.5f * ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
        if (std::abs(m.normals[m.indices[t]].z) < 1e-6f) { // a wall: its top edge's offset
            for (const glm::vec3 &q : {a, b, c}) {
                const float out = std::max({-q.x, q.x - 200.0f, -q.y, q.y - 120.0f});
                jitter = std::max(jitter, out);
            }
            continue;
        }
        EXPECT_GT(up, 0.0f) << "a canopy triangle is folded";
        canopy += up;
        for (const glm::vec3 &q : {a, b, c}) {
            zMin = std::min(zMin, q.z), zMax = std::max(zMax, q.z);
            if (q.x > 1 && q.x < 199 && q.y > 1 && q.y < 119 &&
                !(q.x > 79 && q.x < 121 && q.y > 39 && q.y < 81))
                interior.insert({q.x, q.y});
        }
    }
    const double footprint = 200.0 * 120.0 - 40.0 * 40.0;
    EXPECT_GE(canopy, footprint - 1.0);  // no cracks
    EXPECT_LE(canopy, footprint * 1.05); // nothing twice; the jitter adds a little
    EXPECT_GT(interior.size(), footprint / (4.0 * spacing * spacing)); // interior points
    EXPECT_GE(zMin, 8.0f - 1e-3f);
    EXPECT_LE(zMax, 12.0f + 1e-3f);
    EXPECT_GT(zMax - zMin, 2.0f); // perturbed, not a flat roof
    EXPECT_GT(jitter, 0.1f);      // outline points moved out
    EXPECT_LE(jitter, 0.2f * spacing + 1e-3f);
}

// Without its relief (a far version where the bumps are within a pixel) a wood keeps the same
// jittered outline and walls and covers the same footprint, with no inner points.
TEST(CompactPackTest, AWoodWithoutItsReliefKeepsItsOutline) {
    const std::vector<glm::vec2> v{{0, 0}, {200, 0}, {200, 120}, {0, 120}};
    const std::vector<std::uint32_t> counts{4}, cap{0, 1, 2, 0, 2, 3};
    pack::WoodMesh bumpy, flat;
    pack::woodCanopy(v, counts, cap, 0.0f, 10.0f, bumpy);
    pack::woodCanopy(v, counts, cap, 0.0f, 10.0f, flat, false);
    const auto walls = [](const pack::WoodMesh &m) {
        std::set<std::tuple<float, float, float>> out;
        for (std::size_t i = 0; i < m.positions.size(); ++i)
            if (std::abs(m.normals[i].z) < 1e-6f)
                out.insert({m.positions[i].x, m.positions[i].y, m.positions[i].z});
        return out;
    };
    EXPECT_EQ(walls(flat), walls(bumpy));
    EXPECT_LT(flat.indices.size(), bumpy.indices.size() / 3);
    double area = 0.0;
    for (std::size_t t = 0; t < flat.indices.size(); t += 3) {
        const glm::vec3 a = flat.positions[flat.indices[t]],
                        b = flat.positions[flat.indices[t + 1]],
                        c = flat.positions[flat.indices[t + 2]];
        if (std::abs(flat.normals[flat.indices[t]].z) < 1e-6f) continue; // a wall
        const float up = 0.5f * ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
        EXPECT_GT(up, 0.0f) << "a canopy triangle is folded";
        area += up;
        for (const glm::vec3 &q : {a, b, c}) // every point on the outline, none inside
            EXPECT_TRUE(q.x < 1 || q.x > 199 || q.y < 1 || q.y > 119) << q.x << "," << q.y;
    }
    EXPECT_GE(area, 200.0 * 120.0 - 1.0);
    EXPECT_LE(area, 200.0 * 120.0 * 1.05);
}

// Water is cut out of woods (thesis 3.8.2): a river across a wood leaves no tree in it.
TEST(CompactPackTest, WaterIsCutOutOfWoods) {
    SourceData d;
    d.boundsM = {0, 0, 300, 300};
    Building b;
    b.osmId = 1;
    b.setFootprint({{{250, 250}, {270, 250}, {270, 270}, {250, 270}}, {}});
    b.heightM = 10;
    b.areaM2 = area(b.footprint());
    b.centroidM = centroid(b.footprint());
    d.buildings.push_back(b);
    Area wood, river;
    wood.osmId = 1, wood.cls = AreaClass::Wood;
    wood.polygon = Polygon{{{20, 20}, {220, 20}, {220, 220}, {20, 220}}, {}};
    river.osmId = 2, river.cls = AreaClass::Water;
    river.polygon = Polygon{{{100, 0}, {140, 0}, {140, 300}, {100, 300}}, {}};
    d.areas = {wood, river};
    auto built = buildPackFromData(d, {}, {});
    ASSERT_TRUE(built) << built.error().describe();
    std::set<std::uint32_t> woods;
    for (const auto &f : built->manifest.features)
        if (f.kind == pack::FeatureKind::Wood) woods.insert(f.id);
    ASSERT_FALSE(woods.empty());
    // The outline's jitter moves points out by at most a fifth of the canopy spacing (of the
    // larger piece, 200 x 100 m).
    const float margin = 0.2f * pack::canopySpacingM(200.0f * 100.0f) + 0.01f;
    double inRiver = 0.0, total = 0.0;
    for (const auto &blob : built->blobs) {
        auto tile = decodeTile(blob);
        ASSERT_TRUE(tile);
        for (std::size_t t = 0; t < tile->indices.size(); t += 3) {
            if (!woods.count(tile->featureIds[tile->indices[t]])) continue;
            const glm::vec3 c =
                (tile->positions[tile->indices[t]] + tile->positions[tile->indices[t + 1]] +
                 tile->positions[tile->indices[t + 2]]) /
                3.0f;
            total += 1.0;
            inRiver += c.x > 100 + margin && c.x < 140 - margin ? 1.0 : 0.0;
        }
    }
    EXPECT_GT(total, 0.0);
    EXPECT_EQ(inRiver, 0.0);
}
