// SPDX-License-Identifier: MIT
// DEM input (GDAL) and terrain in the pack, on the bundled SRTM tiles and small DEMs written
// here in the other formats.
#include "codec/TileCodec.h"
#include "io/DemReader.h"
#include "io/OsmReader.h"
#include "pipeline/pipeline.h"

#include <loamap/pack/PackReader.h>
#include <loamap/pack/PackWriter.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace loamap;
using namespace loamap::prep;

namespace {
std::string dem(const char *name) { return std::string(LOAMAP_TEST_DATA_DIR) + "/dem/" + name; }

// Writes `text` to `name` in the test output folder; returns its path.
std::string writeOutput(const char *name, const std::string &text) {
    std::filesystem::create_directories(LOAMAP_TEST_OUTPUT_DIR);
    const std::string path = std::string(LOAMAP_TEST_OUTPUT_DIR) + "/" + name;
    std::ofstream(path) << text;
    return path;
}
} // namespace

TEST(TerrainPackTest, SrtmTileResamplesIntoTheLocalFrame) {
    // Montserrat: the summit is about 1.2 km.
    const LocalFrame frame(41.6, 1.82);
    auto g = readDem(dem("N41E001.hgt"), frame, {-3000, -3000, 3000, 3000}, 60.0);
    ASSERT_TRUE(g) << g.error().describe();
    EXPECT_EQ(g->nx, 101);
    EXPECT_GT(g->maxM, 1000.0f);
    EXPECT_LT(g->maxM, 1300.0f);
    EXPECT_GT(g->minM, 100.0f);
}

TEST(TerrainPackTest, VoidsAreFilledNotPits) {
    // An ESRI ASCII grid with voids (nodata -32768) and a GeoTIFF-free path through GDAL.
    std::ostringstream grid;
    grid << "ncols 20\nnrows 20\nxllcorner 7.40\nyllcorner 43.72\ncellsize 0.001\nNODATA_value "
            "-32768\n";
    for (int j = 0; j < 20; ++j) {
        for (int i = 0; i < 20; ++i)
            grid << ((i > 6 && i < 11 && j > 5 && j < 12) ? -32768 : 100 + i * 5) << ' ';
        grid << '\n';
    }
    const std::string path = writeOutput("voids.asc", grid.str());
    const LocalFrame frame(43.73, 7.41);
    auto g = readDem(path, frame, {-700, -900, 700, 900}, 20.0);
    ASSERT_TRUE(g) << g.error().describe();
    EXPECT_GT(g->voidsFilled, 0u);
    EXPECT_GE(g->minM, 99.0f); // no pit from the -32768 voids
    EXPECT_LE(g->maxM, 200.0f);
}

TEST(TerrainPackTest, BadDemGivesAClearError) {
    auto g = readDem(std::string(LOAMAP_TEST_DATA_DIR) + "/shaders/broken.frag", LocalFrame(0, 0),
                     {0, 0, 100, 100}, 10);
    ASSERT_FALSE(g);
    EXPECT_NE(g.error().describe().find("broken.frag"), std::string::npos);
    auto far = readDem(dem("N41E001.hgt"), LocalFrame(-30.0, 100.0), {0, 0, 100, 100}, 10);
    ASSERT_FALSE(far);
    EXPECT_NE(far.error().message.find("does not cover"), std::string::npos);
}

TEST(TerrainPackTest, MonacoWithTerrainSitsOnTheGround) {
    Settings s;
    s.demPath = dem("N43E007.hgt");
    auto d = readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/monaco-latest.osm.pbf", s);
    ASSERT_TRUE(d);
    auto built = buildPackWithTerrain(*d, s, {});
    ASSERT_TRUE(built) << built.error().describe();
    const pack::Manifest &m = built->manifest;
    ASSERT_TRUE(m.terrain.present);
    EXPECT_GT(m.terrain.tileCount, 0u);
    EXPECT_GT(m.terrain.maxM, 300.0f); // Monaco climbs to ~500 m behind the town
    EXPECT_LT(m.terrain.minM, 5.0f);   // the sea is 0
    // Buildings stand on the terrain: their ground heights vary with the hillside.
    float lo = 1e9f, hi = -1e9f;
    for (const auto &f : m.features)
        if (f.kind == pack::FeatureKind::Building)
            lo = std::min(lo, f.baseM), hi = std::max(hi, f.baseM);
    EXPECT_GT(hi - lo, 50.0f);
    // Terrain tiles decode and round-trip.
    auto bytes = pack::serializePack(m, built->blobs);
    auto reader = pack::PackReader::fromBytes(*bytes);
    ASSERT_TRUE(reader) << reader.error().describe();
    EXPECT_TRUE(reader->manifest().terrain.present);
    std::size_t terrainTiles = 0;
    for (std::size_t t = 0; t < m.tiles.size(); ++t) {
        if (m.tiles[t].loa != pack::kTerrainLoa) continue;
        ++terrainTiles;
        auto tile = decodeTile(*reader->tileBlob(t));
        ASSERT_TRUE(tile) << tile.error().message;
        EXPECT_GT(tile->indices.size(), 3u * 100u); // a grid of up to 64 x 64 cells plus skirts
    }
    EXPECT_EQ(terrainTiles, m.terrain.tileCount);
}

// Regression for the DEM fuzz target's finding: a grid whose pixel size is 0 made every pixel
// coordinate NaN, which reached an int conversion (undefined behaviour). Now a clear error.
TEST(TerrainPackTest, DegenerateGeotransformIsRefused) {
    const std::string path =
        writeOutput("zero-cell.asc",
                    "ncols 3\nnrows 3\nxllcorner 7.40\nyllcorner 43.72\ncellsize 0\n1 2 3\n4 5 "
                    "6\n7 8 9\n");
    auto g = readDem(path, LocalFrame(43.72, 7.40), {-100, -100, 100, 100}, 20.0);
    ASSERT_FALSE(g);
    EXPECT_NE(g.error().describe().find("zero-cell.asc"), std::string::npos);
    EXPECT_NE(g.error().message.find("degenerate"), std::string::npos) << g.error().message;
}
