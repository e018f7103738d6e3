// SPDX-License-Identifier: MIT
// Runs the fuzz entry point (tests/fuzz/PackReaderFuzz.cpp) on deterministic mutations of a
// real pack and a real tile in the normal build, so every CI run covers the reject paths even
// where clang's libFuzzer is not used.
#include "codec/GlbContainer.h"
#include "codec/TileCodec.h"
#include "pipeline/pipeline.h"

#include <loamap/pack/Compress.h>
#include <loamap/pack/PackWriter.h>

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size);

TEST(FuzzReplayTest, MutatedPacksAndTilesNeverCrash) {
    using namespace loamap;
    prep::SourceData d;
    d.boundsM = {0, 0, 100, 100};
    prep::Building b;
    b.osmId = 1;
    b.setFootprint({{{40, 40}, {60, 40}, {60, 60}, {40, 60}}, {}});
    b.heightM = 20;
    b.areaM2 = prep::area(b.footprint());
    b.centroidM = prep::centroid(b.footprint());
    d.buildings.push_back(b);
    // A concave one (ear-clipped on load) and one with a courtyard (stored cap indices).
    b.osmId = 2;
    b.setFootprint({{{5, 5}, {30, 5}, {30, 30}, {20, 30}, {20, 15}, {5, 15}}, {}});
    b.areaM2 = prep::area(b.footprint());
    b.centroidM = prep::centroid(b.footprint());
    d.buildings.push_back(b);
    b.osmId = 3;
    b.setFootprint(
        {{{70, 70}, {95, 70}, {95, 95}, {70, 95}}, {{{78, 78}, {78, 88}, {88, 88}, {88, 78}}}});
    b.areaM2 = prep::area(b.footprint());
    b.centroidM = prep::centroid(b.footprint());
    d.buildings.push_back(b);
    // A named street and a place: the seed carries the LABL and GLYP sections (and ROAD).
    prep::Road r;
    r.osmId = 10;
    r.line = {{0, 50}, {35, 50}, {65, 52}, {100, 50}};
    r.weight = 1;
    r.styleClass = 1;
    r.name = "Rue Émile-Zola";
    d.roads.push_back(r);
    d.places.push_back({11, {50, 20}, "Quartier", 2});
    auto built = prep::buildPackFromData(d, prep::Settings{}, {});
    ASSERT_TRUE(built);
    ASSERT_FALSE(built->manifest.labels.empty());
    ASSERT_FALSE(built->manifest.glyphs.glyphs.empty());
    const auto pack = *pack::serializePack(built->manifest, built->blobs);
    const auto &tile = built->blobs.front();
    ASSERT_EQ(LLVMFuzzerTestOneInput(pack.data(), pack.size()), 0);
    // Seeds for the libFuzzer run in tools/test.sh.
    const std::string seeds = std::string(LOAMAP_TEST_OUTPUT_DIR) + "/fuzz-seeds";
    std::filesystem::create_directories(seeds);
    std::ofstream(seeds + "/tiny.loapack", std::ios::binary)
        .write(reinterpret_cast<const char *>(pack.data()), long(pack.size()));
    std::ofstream(seeds + "/tile.glb", std::ios::binary)
        .write(reinterpret_cast<const char *>(tile.data()), long(tile.size()));
    // The decompressed LOAMAP_prisms stream of the tile: mutations reach the varint layer.
    auto glb = parseGlb(tile);
    ASSERT_TRUE(glb);
    auto view = bufferViewBytes(*glb, 0);
    ASSERT_TRUE(view);
    std::uint32_t plainSize = 0;
    std::memcpy(&plainSize, view->data() + 4, 4);
    const auto stream = *pack::decompressBytes(view->subspan(8), plainSize);
    ASSERT_TRUE(decodePrismStream(stream));
    std::ofstream(seeds + "/prisms.bin", std::ios::binary)
        .write(reinterpret_cast<const char *>(stream.data()), long(stream.size()));
    std::mt19937 rng(7);
    for (const auto *seed : {&pack, &tile, &stream}) {
        for (int i = 0; i < 1500; ++i) {
            std::vector<std::uint8_t> m = *seed;
            const int edits = 1 + int(rng() % 8);
            for (int e = 0; e < edits; ++e) {
                const std::size_t at = rng() % m.size();
                switch (rng() % 3) {
                case 0:
                    m[at] = std::uint8_t(rng());
                    break;
                case 1:
                    m.resize(at + 1);
                    break;
                default:
                    m.insert(m.begin() + long(at), std::uint8_t(rng()));
                }
                if (m.empty()) m.push_back(0);
            }
            LLVMFuzzerTestOneInput(m.data(), m.size());
        }
    }
}
