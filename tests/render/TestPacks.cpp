// SPDX-License-Identifier: MIT
#include "TestPacks.h"

#include "io/OsmReader.h"
#include "io/SurfaceMesh.h"

#include <loamap/pack/PackWriter.h>

#include <gtest/gtest.h>

namespace loamap::test {

std::shared_ptr<const pack::PackReader> packFrom(prep::SourceData data, prep::Settings s) {
    auto built = prep::buildPackFromData(std::move(data), s, {});
    EXPECT_TRUE(built) << built.error().describe();
    auto bytes = pack::serializePack(built->manifest, built->blobs);
    auto reader = pack::PackReader::fromBytes(*bytes, "synthetic.loapack");
    EXPECT_TRUE(reader) << reader.error().describe();
    return std::make_shared<const pack::PackReader>(std::move(*reader));
}

std::shared_ptr<const pack::PackReader> monacoWith(std::uint32_t maxTileTriangles) {
    auto d = prep::readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/monaco-latest.osm.pbf", {});
    EXPECT_TRUE(d);
    prep::Settings s;
    s.maxTileTriangles = maxTileTriangles;
    return packFrom(std::move(*d), s);
}

const std::shared_ptr<const pack::PackReader> &monaco() {
    static std::shared_ptr<const pack::PackReader> p =
        monacoWith(prep::Settings{}.maxTileTriangles);
    return p;
}

std::shared_ptr<const pack::PackReader> montserratWith(std::vector<prep::Building> buildings,
                                                       const std::string &name) {
    prep::SourceData d;
    d.originLatDeg = 41.60;
    d.originLonDeg = 1.82;
    d.boundsM = {-4000, -3000, 4000, 3000};
    d.buildings = std::move(buildings);
    prep::Settings s;
    s.demPath = std::string(LOAMAP_TEST_DATA_DIR) + "/dem/N41E001.hgt";
    s.terrainSpacingM = 60.0;
    s.loaEdgesM = {600.0}; // the fixed table (then x2.2) the distances below were chosen for
    auto built = prep::buildPackWithTerrain(d, s, {});
    EXPECT_TRUE(built) << built.error().describe();
    if (!built) return nullptr;
    auto bytes = pack::serializePack(built->manifest, built->blobs);
    EXPECT_TRUE(bytes);
    if (!bytes) return nullptr;
    return std::make_shared<const pack::PackReader>(*pack::PackReader::fromBytes(*bytes, name));
}

std::shared_ptr<const pack::PackReader> monacoWithTerrain() {
    static std::shared_ptr<const pack::PackReader> p = [] {
        auto d =
            prep::readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/monaco-latest.osm.pbf", {});
        EXPECT_TRUE(d);
        prep::Settings s;
        s.demPath = std::string(LOAMAP_TEST_DATA_DIR) + "/dem/N43E007.hgt";
        auto built = prep::buildPackWithTerrain(std::move(*d), s, {});
        EXPECT_TRUE(built) << built.error().describe();
        if (!built) return std::shared_ptr<const pack::PackReader>();
        auto bytes = pack::serializePack(built->manifest, built->blobs);
        auto reader = pack::PackReader::fromBytes(*bytes, "monaco-terrain.loapack");
        EXPECT_TRUE(reader) << reader.error().describe();
        return std::make_shared<const pack::PackReader>(std::move(*reader));
    }();
    return p;
}

prep::Building gabledBuilding(std::int64_t id, double cx, double cy, double width, double length,
                              double eaveM, double ridgeM) {
    const double x0 = cx - 0.5 * width, x1 = cx + 0.5 * width;
    const double y0 = cy - 0.5 * length, y1 = cy + 0.5 * length;
    const std::vector<glm::dvec3> v = {
        {x0, y0, 0},     {x1, y0, 0},     {x1, y1, 0},     {x0, y1, 0},      {x0, y0, eaveM},
        {x1, y0, eaveM}, {x1, y1, eaveM}, {x0, y1, eaveM}, {cx, y0, ridgeM}, {cx, y1, ridgeM}};
    // Floor, gables (south, north), walls (east, west), roofs (east, west); outward.
    const std::vector<prep::SurfaceRings> solid = {
        {{0, 3, 2, 1}}, {{0, 1, 5, 8, 4}}, {{2, 3, 7, 9, 6}}, {{1, 2, 6, 5}},
        {{3, 0, 4, 7}}, {{5, 6, 9, 8}},    {{7, 4, 8, 9}}};
    prep::SurfaceMeshStats stats;
    prep::Building b = rectBuilding(id, x0, y0, x1, y1, ridgeM);
    b.setMesh(prep::meshOfSurfaces(v, {solid}, 0.0, stats));
    b.source = pack::kFeatureSourceCityJson;
    b.lodTenths = 22;
    EXPECT_TRUE(b.mesh());
    EXPECT_EQ(stats.failed, 0u);
    return b;
}

prep::Building rectBuilding(std::int64_t osmId, double x0, double y0, double x1, double y1,
                            double heightM) {
    prep::Building b;
    b.osmId = osmId;
    b.setFootprint({{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}});
    b.heightM = heightM;
    b.areaM2 = prep::area(b.footprint());
    b.centroidM = prep::centroid(b.footprint());
    return b;
}

std::uint32_t idAt(const std::vector<std::uint8_t> &ids, int w, int x, int y) {
    const std::uint8_t *p = ids.data() + (std::size_t(y) * w + x) * 4;
    return (std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2];
}

} // namespace loamap::test
