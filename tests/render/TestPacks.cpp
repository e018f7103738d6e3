// SPDX-License-Identifier: MIT
#include "TestPacks.h"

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

prep::Building rectBuilding(std::int64_t osmId, double x0, double y0, double x1, double y1,
                            double heightM) {
    prep::Building b;
    b.osmId = osmId;
    b.footprint.outer = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    b.heightM = heightM;
    b.areaM2 = prep::area(b.footprint);
    b.centroidM = prep::centroid(b.footprint);
    return b;
}

std::uint32_t idAt(const std::vector<std::uint8_t> &ids, int w, int x, int y) {
    const std::uint8_t *p = ids.data() + (std::size_t(y) * w + x) * 4;
    return (std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2];
}

} // namespace loamap::test
