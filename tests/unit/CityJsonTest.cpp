// SPDX-License-Identifier: MIT
// CityJSON input (issue 18): the bundled Delft (LoD1, EPSG:7415, roads and land use) and Zürich
// (LoD2, EPSG:2056, building parts) files, reprojection against known coordinates, and bad
// documents. The expected counts and height ranges were computed from the files with python3
// json (height = highest - lowest vertex of a building and its parts).
#include "io/CityJsonReader.h"
#include "io/Readers.h"
#include "model.h"
#include "pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

using namespace loamap;
using namespace loamap::prep;

namespace {

const std::string kDir = std::string(LOAMAP_TEST_DATA_DIR) + "/cityjson/";

Settings settings() {
    Settings s;
    s.threads = 1;
    s.labels = false;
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
    EXPECT_GT(d->areas.size(), 100u);   // land use, plant cover, water
    auto built = buildPackFromData(*d, settings(), {});
    ASSERT_TRUE(built) << built.error().describe();
    // LOAs coarsen: the road surfaces bound LOA1's cells, LOA2 is the whole area.
    ASSERT_GE(built->report.cellsPerLoa.size(), 2u);
    EXPECT_GT(built->report.cellsPerLoa[0], 5u);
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
