// SPDX-License-Identifier: MIT
// CityJSON input: the bundled Delft (LoD1, EPSG:7415, roads and land use) and Zürich
// (LoD2, EPSG:2056, building parts) files, reprojection against known coordinates, and bad
// documents. The expected counts and height ranges were computed from the files with python3
// json (height = highest - lowest vertex of a building and its parts).
#include "io/CityJsonReader.h"
#include "io/Readers.h"
#include "model/model.h"
#include "pipeline/pipeline.h"

#include <loamap/pack/PackReader.h>
#include <loamap/pack/PackWriter.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <tuple>

using namespace loamap;
using namespace loamap::prep;

namespace {

const std::string kDir = std::string(LOAMAP_TEST_DATA_DIR) + "/cityjson/";

Settings settings() {
    Settings s;
    s.threads = 1;
    s.labels = false;
    s.allLoas = true; // the cells' hierarchy on small models: also the LOAs beyond the reach
    return s;
}

// One 10 x 10 m, 12 m tall LoD1 box centred on (x, y) of `epsg`, as a CityJSON 2.0 document.
nlohmann::json box(double x, double y, int epsg) {
    nlohmann::json doc = {
        {"type", "CityJSON"},
        {"version", "2.0"},
        {"transform", {{"scale", {0.001, 0.001, 0.001}}, {"translate", {x, y, 0.0}}}},
        {"metadata",
         {{"referenceSystem", "https://www.opengis.net/def/crs/EPSG/0/" + std::to_string(epsg)}}}};
    doc["vertices"] = nlohmann::json::array();
    for (int z : {0, 12000})
        for (auto [dx, dy] : {std::pair{-5000, -5000}, {5000, -5000}, {5000, 5000}, {-5000, 5000}})
            doc["vertices"].push_back({dx, dy, z});
    doc["CityObjects"]["b1"] = {{"type", "Building"},
                                {"geometry",
                                 {{{"type", "Solid"},
                                   {"lod", "1"},
                                   {"boundaries",
                                    {{{{0, 1, 2, 3}},
                                      {{4, 5, 6, 7}},
                                      {{0, 1, 5, 4}},
                                      {{1, 2, 6, 5}},
                                      {{2, 3, 7, 6}},
                                      {{3, 0, 4, 7}}}}}}}}};
    return doc;
}

// A gabled house, 10 m across (x), 20 m along its ridge (y), walls 10 m, ridge 16 m, as an
// LoD2 solid centred on (x, y); `flip` writes every ring the wrong way round.
nlohmann::json gabled(double x, double y, bool flip = false) {
    nlohmann::json doc = box(x, y, 7415);
    doc["vertices"] = {{-5000, -10000, 0},   {5000, -10000, 0},      {5000, 10000, 0},
                       {-5000, 10000, 0},    {-5000, -10000, 10000}, {5000, -10000, 10000},
                       {5000, 10000, 10000}, {-5000, 10000, 10000},  {0, -10000, 16000},
                       {0, 10000, 16000}};
    std::vector<std::vector<int>> rings = {{0, 3, 2, 1}, {0, 1, 5, 8, 4}, {2, 3, 7, 9, 6},
                                           {1, 2, 6, 5}, {3, 0, 4, 7},    {5, 6, 9, 8},
                                           {7, 4, 8, 9}};
    nlohmann::json shell = nlohmann::json::array();
    for (auto r : rings) {
        if (flip) std::reverse(r.begin(), r.end());
        nlohmann::json surface = nlohmann::json::array();
        surface.push_back(r);
        shell.push_back(surface);
    }
    nlohmann::json solid = nlohmann::json::array();
    solid.push_back(shell);
    nlohmann::json geometry = {{"type", "Solid"}, {"lod", "2.2"}};
    geometry["boundaries"] = solid;
    doc["CityObjects"]["b1"]["geometry"] = nlohmann::json::array();
    doc["CityObjects"]["b1"]["geometry"].push_back(geometry);
    return doc;
}

Result<SourceData> read(const nlohmann::json &doc, const Settings &s = settings()) {
    const std::string text = doc.dump();
    return readCityJsonBuffer({reinterpret_cast<const std::uint8_t *>(text.data()), text.size()}, s,
                              "test.city.json");
}

std::pair<double, double> heightRange(const SourceData &d) {
    double lo = 1e9, hi = -1e9;
    for (const Building &b : d.buildings)
        lo = std::min(lo, b.heightM), hi = std::max(hi, b.heightM);
    return {lo, hi};
}

} // namespace

TEST(CityJsonTest, DelftLod1PacksWithItsRoadsAsCellBoundaries) {
    auto d = readSource(kDir + "delft.json", settings());
    ASSERT_TRUE(d) << d.error().describe();
    EXPECT_EQ(d->stats.buildingsRead, 160u);
    EXPECT_EQ(d->buildings.size(), 160u);
    const auto [lo, hi] = heightRange(*d);
    EXPECT_NEAR(lo, 0.73, 0.01);
    EXPECT_NEAR(hi, 8.29, 0.01);
    EXPECT_GT(d->barriers.size(), 50u); // 143 road objects, some in several pieces
    // Plant cover, water and the road surfaces (drawn as roads); the 81 LandUse objects are
    // all paving and yards (3D BGT "erf", "open/gesloten verharding", "onverhard"): not green,
    // they stay in their cells.
    std::size_t green = 0, roads = 0, water = 0;
    for (const Area &a : d->areas) {
        green += a.cls == AreaClass::Green ? 1 : 0;
        roads += a.cls == AreaClass::Road ? 1 : 0;
        water += a.cls == AreaClass::Water ? 1 : 0;
    }
    EXPECT_EQ(roads, d->barriers.size());
    EXPECT_GE(green, 126u); // 126 PlantCover "groenvoorziening", some in several pieces
    EXPECT_GE(water, 3u);
    EXPECT_EQ(d->stats.skipped.at("CityJSON LandUse not vegetation (left in its cell)"), 81u);
    auto built = buildPackFromData(*d, settings(), {});
    ASSERT_TRUE(built) << built.error().describe();
    // LOAs coarsen: the road surfaces bound LOA1's cells, LOA2 is the whole area.
    ASSERT_GE(built->report.cellsPerLoa.size(), 2u);
    EXPECT_GT(built->report.cellsPerLoa[0], 1u);
    EXPECT_LT(built->report.cellsPerLoa[0], 40u);
    EXPECT_EQ(built->report.cellsPerLoa.back(), 1u);
    EXPECT_GT(built->report.landmarksPerLevel.at(0), 0u);
}

TEST(CityJsonTest, ZurichLod2PartsAreOneBuildingEach) {
    auto d = readSource(kDir + "zurich_subset_lod2.json", settings());
    ASSERT_TRUE(d) << d.error().describe();
    EXPECT_EQ(d->stats.buildingsRead, 49u); // 161 parts under 49 buildings
    EXPECT_EQ(d->buildings.size(), 49u);
    const auto [lo, hi] = heightRange(*d);
    EXPECT_NEAR(lo, 4.0, 0.01);
    EXPECT_NEAR(hi, 31.36, 0.01);
    EXPECT_EQ(d->stats.repaired.count("CityJSON buildings from LoD2 (height = top - ground)"), 1u);
    // Scattered over about 9 x 10 km.
    EXPECT_GT(d->boundsM[2] - d->boundsM[0], 5000.0);
    auto built = buildPackFromData(*d, settings(), {});
    ASSERT_TRUE(built) << built.error().describe();
}

TEST(CityJsonTest, ReprojectsKnownPointsWithinHalfAMetre) {
    // The RD New origin, Amersfoort's Onze Lieve Vrouwetoren: (155000, 463000) is
    // 52.15517440 N, 5.38720621 E. The building is centred on it, so is the pack's frame.
    auto rd = read(box(155000.0, 463000.0, 7415));
    ASSERT_TRUE(rd) << rd.error().describe();
    const double mPerDegLat = 111250.0, mPerDegLon = 111320.0 * std::cos(52.155 * M_PI / 180.0);
    EXPECT_NEAR((rd->originLatDeg - 52.15517440) * mPerDegLat, 0.0, 0.5);
    EXPECT_NEAR((rd->originLonDeg - 5.38720621) * mPerDegLon, 0.0, 0.5);
    ASSERT_EQ(rd->buildings.size(), 1u);
    EXPECT_NEAR(rd->buildings[0].heightM, 12.0, 1e-6);
    EXPECT_NEAR(rd->buildings[0].areaM2, 100.0, 0.5); // metres survive the round trip
    // LV95's false origin (2600000, 1200000) is the old Bern observatory: 46.95108 N, 7.43863 E
    // (swisstopo: 46 57' 03.898", 7 26' 19.069").
    auto ch = read(box(2600000.0, 1200000.0, 2056));
    ASSERT_TRUE(ch) << ch.error().describe();
    EXPECT_NEAR((ch->originLatDeg - 46.9510828) * 111180.0, 0.0, 0.5);
    EXPECT_NEAR((ch->originLonDeg - 7.4386303) * 111320.0 * std::cos(46.951 * M_PI / 180.0), 0.0,
                0.5);
}

TEST(CityJsonTest, BadDocumentsAreClearErrorsOrCountedSkips) {
    auto expectError = [](const Result<SourceData> &r, const std::string &part) {
        ASSERT_FALSE(r);
        EXPECT_NE(r.error().describe().find(part), std::string::npos) << r.error().describe();
        EXPECT_NE(r.error().describe().find("test.city.json"), std::string::npos);
    };
    const std::string broken = "{\"type\": \"CityJSON\", \"version\": ";
    expectError(
        readCityJsonBuffer({reinterpret_cast<const std::uint8_t *>(broken.data()), broken.size()},
                           settings(), "test.city.json"),
        "not valid JSON");
    nlohmann::json doc = box(155000.0, 463000.0, 7415);
    doc["version"] = "1.0";
    expectError(read(doc), "version \"1.0\" is not supported");
    doc = box(155000.0, 463000.0, 7415);
    doc.erase("vertices");
    expectError(read(doc), "no \"vertices\"");
    doc = box(155000.0, 463000.0, 7415);
    doc.erase("transform");
    expectError(read(doc), "no \"transform\"");
    doc = box(155000.0, 463000.0, 7415);
    doc.erase("metadata");
    expectError(read(doc), "--crs");
    Settings withCrs = settings();
    withCrs.crs = "EPSG:7415";
    EXPECT_TRUE(read(doc, withCrs)); // --crs supplies it
    expectError(read(box(0.0, 0.0, 999999)), "unknown CRS EPSG:999999");
    // An index out of range: that surface is skipped and counted, the rest stays.
    doc = box(155000.0, 463000.0, 7415);
    doc["CityObjects"]["b1"]["geometry"][0]["boundaries"][0][1][0][0] = 4000;
    auto skipped = read(doc);
    ASSERT_TRUE(skipped) << skipped.error().describe();
    EXPECT_EQ(skipped->stats.skipped.at("CityJSON surfaces with vertex indices out of range"), 1u);
    // An empty building is skipped and counted; a file with nothing else is an error.
    doc = box(155000.0, 463000.0, 7415);
    doc["CityObjects"]["b2"] = {{"type", "Building"}, {"geometry", nlohmann::json::array()}};
    auto empty = read(doc);
    ASSERT_TRUE(empty);
    EXPECT_EQ(empty->stats.skipped.at("CityJSON buildings without geometry"), 1u);
    doc["CityObjects"].erase("b1");
    expectError(read(doc), "no buildings or areas");
    // Vertices that are not integers.
    doc = box(155000.0, 463000.0, 7415);
    doc["vertices"][2] = {1.5, "x", 0};
    expectError(read(doc), "vertex 2 is not 3 integers");
}

TEST(CityJsonTest, OsmLineworkLandsInTheModelsFrame) {
    // A residential square of 41 x 44 m around the Amersfoort box, and a road 50 km away.
    const double lat = 52.15517440, lon = 5.38720621, dLat = 0.0002, dLon = 0.0003;
    std::string osm = "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6'>\n";
    const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int i = 0; i < 4; ++i)
        osm += "<node id='" + std::to_string(i + 1) + "' version='1' lat='" +
               std::to_string(lat + corners[i][1] * dLat) + "' lon='" +
               std::to_string(lon + corners[i][0] * dLon) + "'/>\n";
    osm += "<node id='10' version='1' lat='52.6' lon='5.4'/><node id='11' version='1' lat='52.6' "
           "lon='5.41'/>\n";
    osm += "<way id='100' version='1'><nd ref='1'/><nd ref='2'/><nd ref='3'/><nd ref='4'/><nd "
           "ref='1'/><tag k='highway' v='residential'/><tag k='name' v='Ring'/></way>\n";
    osm += "<way id='101' version='1'><nd ref='10'/><nd ref='11'/><tag k='highway' "
           "v='residential'/></way>\n</osm>\n";
    const std::string dir = std::string(LOAMAP_TEST_OUTPUT_DIR);
    std::filesystem::create_directories(dir);
    const std::string osmPath = dir + "/linework.osm";
    std::ofstream(osmPath) << osm;
    auto d = read(box(155000.0, 463000.0, 7415));
    ASSERT_TRUE(d) << d.error().describe();
    ASSERT_TRUE(d->roads.empty());
    ASSERT_TRUE(addOsmLinework(*d, osmPath, settings()));
    ASSERT_EQ(d->roads.size(), 1u); // the far road does not reach the model
    EXPECT_EQ(d->roads[0].name, "Ring");
    // Its south-west corner, 0.0003 deg west and 0.0002 deg south of the box's centre.
    const glm::dvec2 sw = d->roads[0].line[0], c = d->buildings[0].centroidM;
    EXPECT_NEAR(sw.x - c.x, -0.0003 * 111320.0 * std::cos(lat * M_PI / 180.0), 1.0);
    EXPECT_NEAR(sw.y - c.y, -0.0002 * 111250.0, 1.0);
    auto built = buildPackFromData(*d, settings(), {});
    ASSERT_TRUE(built) << built.error().describe();
    ASSERT_GE(built->report.cellsPerLoa.size(), 2u); // the ring's cell, then the whole area
    EXPECT_GE(built->report.cellsPerLoa[0], 1u);
}

TEST(CityJsonTest, Lod2BuildingKeepsItsRoofAsAnOutwardMesh) {
    for (bool flip : {false, true}) {
        SCOPED_TRACE(flip ? "rings written clockwise" : "rings as CityJSON wants them");
        auto d = read(gabled(155000.0, 463000.0, flip));
        ASSERT_TRUE(d) << d.error().describe();
        ASSERT_EQ(d->buildings.size(), 1u);
        const Building &b = d->buildings[0];
        EXPECT_NEAR(b.heightM, 16.0, 1e-6);
        EXPECT_NEAR(b.areaM2, 200.0, 0.5);
        EXPECT_EQ(b.lodTenths, 22);
        EXPECT_EQ(b.source, pack::kFeatureSourceCityJson);
        ASSERT_TRUE(b.mesh());
        const ModelMesh &m = *b.mesh();
        ASSERT_EQ(m.positions.size(), m.normals.size());
        // Floor left out: 2 gables (3 triangles each), 2 walls and 2 roofs (2 each).
        EXPECT_EQ(m.indices.size() / 3, 14u);
        const glm::dvec3 centre(b.centroidM, 8.0);
        double volume = 0.0, ridgeX = 0.0, top = 0.0;
        for (std::size_t k = 0; k < m.indices.size(); k += 3) {
            const glm::dvec3 a(m.positions[m.indices[k]]), bb(m.positions[m.indices[k + 1]]),
                c(m.positions[m.indices[k + 2]]);
            const glm::dvec3 n = glm::cross(bb - a, c - a);
            // Convex: every face looks away from the centre, and its normal agrees.
            EXPECT_GT(glm::dot(n, (a + bb + c) / 3.0 - centre), 0.0) << "triangle " << k / 3;
            EXPECT_GT(glm::dot(n, glm::dvec3(m.normals[m.indices[k]])), 0.0);
            const glm::dvec3 o(b.centroidM, 0.0);
            volume += glm::dot(a - o, glm::cross(bb - o, c - o)) / 6.0;
        }
        for (const glm::vec3 &p : m.positions)
            if (p.z > top) top = p.z, ridgeX = p.x;
        EXPECT_NEAR(top, 16.0, 1e-3);
        EXPECT_NEAR(ridgeX, b.centroidM.x, 0.01) << "the ridge runs over the middle";
        EXPECT_NEAR(volume, 10 * 20 * 10 + 0.5 * 10 * 6 * 20, 1.0);
    }
    // --model-geometry none: footprints only.
    Settings s = settings();
    s.modelGeometry = Settings::ModelGeometry::None;
    auto d = read(gabled(155000.0, 463000.0), s);
    ASSERT_TRUE(d);
    EXPECT_FALSE(d->buildings.at(0).mesh());
}

TEST(CityJsonTest, BadSurfacesAreCountedAndLeftOutOfTheMesh) {
    nlohmann::json doc = gabled(155000.0, 463000.0);
    auto &v = doc["vertices"];
    const int n = int(v.size());
    v.push_back({-5000, -10000, 20000}); // n: a bow tie over the west wall's corners
    v.push_back({3000, 0, 12000});       // n + 1: bends the east roof by 0.4 m
    auto &shell = doc["CityObjects"]["b1"]["geometry"][0]["boundaries"][0];
    shell.push_back(nlohmann::json::array({nlohmann::json::array({3, n, 0, 7})})); // crosses itself
    shell[5] = nlohmann::json::array(
        {nlohmann::json::array({5, 6, 9, n + 1, 8})}); // east roof, not planar
    // No area:
    shell.push_back(nlohmann::json::array({nlohmann::json::array({4, 4, 4})}));
    // A vertex written twice and a ring closed by its first vertex, as real files do:
    // triangulated all the same.
    shell[4] = nlohmann::json::array({nlohmann::json::array({3, 0, 0, 4, 7, 3})});
    shell[6] = nlohmann::json::array({nlohmann::json::array({7, 4, 8, 9, 9})});

    auto d = read(doc);
    ASSERT_TRUE(d) << d.error().describe();
    ASSERT_EQ(d->buildings.size(), 1u);
    ASSERT_TRUE(d->buildings[0].mesh());
    EXPECT_EQ(d->stats.skipped.at(
                  "CityJSON surfaces degenerate or self-intersecting (left out of meshes)"),
              2u);
    EXPECT_EQ(d->stats.repaired.at(
                  "CityJSON surfaces non-planar by > 0.1 m (triangulated in their plane)"),
              1u);
    // The gable's 14 triangles, one more for the bent roof's fifth vertex.
    EXPECT_EQ(d->buildings[0].mesh()->indices.size() / 3, 15u);
}

TEST(CityJsonTest, ZurichLandmarksArePackedAsTheirOwnMeshes) {
    auto d = readSource(kDir + "zurich_subset_lod2.json", settings());
    ASSERT_TRUE(d) << d.error().describe();
    for (const Building &b : d->buildings)
        EXPECT_TRUE(b.mesh()) << "every LoD2 building has its mesh";
    for (auto mode : {Settings::ModelGeometry::Landmarks, Settings::ModelGeometry::All,
                      Settings::ModelGeometry::None}) {
        Settings s = settings();
        s.modelGeometry = mode;
        auto built = buildPackFromData(*d, s, {});
        ASSERT_TRUE(built) << built.error().describe();
        auto bytes = pack::serializePack(built->manifest, built->blobs);
        ASSERT_TRUE(bytes);
        auto reader = pack::PackReader::fromBytes(*bytes, "zurich.loapack");
        ASSERT_TRUE(reader) << reader.error().describe();
        std::size_t landmarks = 0, buildings = 0, meshes = 0;
        for (const pack::Feature &f : reader->manifest().features) {
            if (f.kind == pack::FeatureKind::Landmark) landmarks++;
            if (f.kind == pack::FeatureKind::Building) buildings++;
            if (f.kind == pack::FeatureKind::Landmark || f.kind == pack::FeatureKind::Building ||
                f.kind == pack::FeatureKind::Block) {
                EXPECT_EQ(f.source, pack::kFeatureSourceCityJson) << "feature " << f.id;
            }
            if (f.kind == pack::FeatureKind::Landmark || f.kind == pack::FeatureKind::Building) {
                EXPECT_EQ(f.lodTenths, 20) << "feature " << f.id;
            }
            meshes += f.modelMesh ? 1 : 0;
        }
        ASSERT_GT(landmarks, 0u);
        const std::size_t expected = mode == Settings::ModelGeometry::None ? 0
                                     : mode == Settings::ModelGeometry::Landmarks
                                         ? landmarks
                                         : landmarks + buildings;
        EXPECT_EQ(meshes, expected);
    }
}

TEST(CityJsonTest, LandUseIsGreenOnlyWhenItsAttributesSayVegetation) {
    // Four 20 x 20 m squares beside the box, each a MultiSurface with its attributes.
    nlohmann::json doc = box(155000.0, 463000.0, 7415);
    auto &v = doc["vertices"];
    const std::vector<std::tuple<std::string, std::string, std::string, AreaClass>> cases = {
        {"LandUse", "class", "Park", AreaClass::Green},
        {"LandUse", "function", "forest", AreaClass::Wood},
        {"LandUse", "bgt_fysiekvoorkomen", "gesloten verharding", AreaClass::Road}, // not drawn
        {"LandUse", "class", "parking", AreaClass::Road}, // not drawn: not a park
        {"PlantCover", "class", "bos", AreaClass::Wood},
        {"PlantCover", "class", "groenvoorziening", AreaClass::Green},
        {"Road", "function", "rijbaan lokale weg", AreaClass::Road}};
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const int base = int(v.size()), x = 20000 + 25000 * int(i);
        for (auto [dx, dy] : {std::pair{0, 0}, {20000, 0}, {20000, 20000}, {0, 20000}})
            v.push_back({x + dx, dy, 0});
        nlohmann::json geometry = {{"type", "MultiSurface"}, {"lod", "1"}};
        geometry["boundaries"] = nlohmann::json::array(
            {nlohmann::json::array({nlohmann::json::array({base, base + 1, base + 2, base + 3})})});
        nlohmann::json object = {{"type", std::get<0>(cases[i])}};
        object["attributes"][std::get<1>(cases[i])] = std::get<2>(cases[i]);
        object["geometry"] = nlohmann::json::array({geometry});
        std::string key = "a";
        key += std::to_string(i); // (GCC 12 -Wrestrict misfires on "a" + string)
        doc["CityObjects"][key] = object;
    }
    auto d = read(doc);
    ASSERT_TRUE(d) << d.error().describe();
    // The paved land use is left out; the road is a barrier and a drawn road surface.
    ASSERT_EQ(d->areas.size(), cases.size() - 2);
    EXPECT_EQ(d->stats.skipped.at("CityJSON LandUse not vegetation (left in its cell)"), 2u);
    EXPECT_EQ(d->barriers.size(), 1u);
    std::vector<AreaClass> expected;
    for (const auto &c : cases)
        if (std::get<0>(c) != "LandUse" || std::get<3>(c) != AreaClass::Road)
            expected.push_back(std::get<3>(c));
    std::vector<AreaClass> got;
    for (const Area &a : d->areas)
        got.push_back(a.cls);
    EXPECT_EQ(got, expected);
    EXPECT_EQ(d->areas.back().roadStyle, 1);
}
