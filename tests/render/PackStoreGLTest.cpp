// SPDX-License-Identifier: MIT
// The pack store: a folder of region packs (the sample cut into a west and an east pack, as an
// app downloads regions) shown as the camera needs them, an east pack replaced by a newer one
// while frames are drawn (each settled frame is the old map's or the new one's, never a mix),
// a file rewritten in place under the renderer (no crash, the old pack kept until the new
// opens), the disk budget. Real data: the sample (© OpenStreetMap contributors, ODbL).
#include "RenderHarness.h"
#include "pipeline/pipeline.h"

#include <loamap/Geodesy.h>
#include <loamap/MapRenderer.h>
#include <loamap/PackStore.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace loamap;
namespace fs = std::filesystem;

namespace {

constexpr int W = 240, H = 180;

class PackStoreGLTest : public test::GlTest {};

std::vector<std::uint8_t> bytesOf(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// The sample west or east of `cutLon` into `path`; `heightM`: the default building height
// (a different one makes a visibly different pack of the same region).
void packHalf(const std::string &path, double cutLon, bool east, double heightM = 9.0) {
    prep::Settings s;
    s.bboxDeg = east ? std::array<double, 4>{cutLon, 42.0, 9.0, 45.0}
                     : std::array<double, 4>{6.0, 42.0, cutLon, 45.0};
    s.defaultHeightM = heightM;
    auto r = prep::buildPack(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/monaco-latest.osm.pbf", path,
                             s, {});
    ASSERT_TRUE(r) << r.error().describe();
}

std::vector<std::uint8_t> settled(tools::Headless &h, MapRenderer &map) {
    h.context.bindTarget();
    EXPECT_TRUE(loamap::testing::inspect(map).renderSettled(W, H).settled);
    return h.context.readRgba();
}

} // namespace

TEST_F(PackStoreGLTest, RegionsFollowTheCameraAndAreReplacedBetweenFrames) {
    tools::Headless *h = target(W, H);
    const fs::path dir = fs::path(LOAMAP_TEST_OUTPUT_DIR) / "pack-store";
    fs::remove_all(dir);
    fs::create_directories(dir / "downloads");
    const double cut = 7.4242; // through the sample's middle
    packHalf((dir / "west.loapack").string(), cut, false);
    packHalf((dir / "east.loapack").string(), cut, true);
    packHalf((dir / "downloads/east-v2.loapack").string(), cut, true, 30.0);
    ASSERT_FALSE(HasFailure());

    auto base = pack::PackReader::open((dir / "west.loapack").string());
    ASSERT_TRUE(base);
    auto westPack = std::make_shared<const pack::PackReader>(std::move(*base));
    MapOptions o;
    o.labels.enabled = false;
    auto made = MapRenderer::create(westPack, o);
    ASSERT_TRUE(made);
    MapRenderer &map = **made;
    const pack::Origin &wo = westPack->manifest().origin;
    const glm::dvec3 cutAt = geodeticToEnu(wo.latDeg, wo.lonDeg, wo.heightM, wo.latDeg, cut, 0.0);
    const Camera atCut = Camera::lookAt(glm::dvec3(cutAt.x, cutAt.y, 0.0), 700.0, 50.0, 20.0);
    map.setCamera(atCut);

    PackStoreOptions so;
    so.reachM = 3000.0;
    auto opened = PackStore::open((dir).string(), so);
    ASSERT_TRUE(opened);
    PackStore &store = **opened;
    EXPECT_EQ(store.regions(), (std::vector<std::string>{"east", "west"}));
    auto changed = store.sync(map);
    ASSERT_TRUE(changed) << changed.error().describe();
    EXPECT_TRUE(*changed);
    EXPECT_EQ(store.shown(), std::vector<std::string>{"east"}); // west is the map's own
    EXPECT_EQ(map.packCount(), 2u);
    EXPECT_FALSE(*store.sync(map)); // nothing new
    const std::vector<std::uint8_t> before = settled(*h, map);

    // The same two packs added by hand draw the same frame.
    auto byHand = MapRenderer::create(westPack, o);
    ASSERT_TRUE(byHand);
    auto eastFile = pack::PackReader::open((dir / "east.loapack").string());
    ASSERT_TRUE(eastFile);
    ASSERT_TRUE((*byHand)->addPack(std::make_shared<const pack::PackReader>(std::move(*eastFile))));
    (*byHand)->setCamera(atCut);
    EXPECT_EQ(settled(*h, **byHand), before);

    // Out of reach the east pack goes; back, it comes again.
    map.setCamera(Camera::lookAt(glm::dvec3(cutAt.x - 20000.0, cutAt.y, 0.0), 700.0, 50.0, 0.0));
    EXPECT_TRUE(*store.sync(map));
    EXPECT_EQ(map.packCount(), 1u);
    map.setCamera(atCut);
    EXPECT_TRUE(*store.sync(map));
    EXPECT_EQ(map.packCount(), 2u);
    EXPECT_EQ(settled(*h, map), before);

    // A newer east pack installed while frames are drawn: until the next sync the frames are
    // the old map's; after it, the new one's (taller buildings), as a fresh map draws it.
    ASSERT_TRUE(store.install("east", bytesOf((dir / "downloads/east-v2.loapack").string())));
    EXPECT_EQ(settled(*h, map), before);
    EXPECT_TRUE(*store.sync(map));
    const std::vector<std::uint8_t> after = settled(*h, map);
    EXPECT_NE(after, before);
    test::saveOutput("pack_store_before", {W, H, before});
    test::saveOutput("pack_store_after", {W, H, after});
    auto fresh = MapRenderer::create(westPack, o);
    auto v2 = pack::PackReader::open((dir / "downloads/east-v2.loapack").string());
    ASSERT_TRUE(fresh && v2);
    ASSERT_TRUE((*fresh)->addPack(std::make_shared<const pack::PackReader>(std::move(*v2))));
    (*fresh)->setCamera(atCut);
    EXPECT_EQ(settled(*h, **fresh), after);

    // Rewritten in place under the renderer (the same file cut short): frames go on, the
    // store keeps the pack it shows and names the problem; once the file is whole it is shown.
    const std::vector<std::uint8_t> v2bytes = bytesOf((dir / "east.loapack").string());
    {
        std::ofstream out(dir / "east.loapack", std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char *>(v2bytes.data()), 1000);
    }
    map.trimMemory(0.0); // tiles must be read again from the cut file
    h->context.bindTarget();
    for (int i = 0; i < 20; ++i)
        map.render(W, H);
    EXPECT_FALSE(*store.sync(map));
    ASSERT_EQ(store.problems().size(), 1u);
    EXPECT_NE(store.problems()[0].find("east"), std::string::npos) << store.problems()[0];
    {
        std::ofstream out(dir / "east.loapack", std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char *>(v2bytes.data()), std::streamsize(v2bytes.size()));
    }
    EXPECT_TRUE(*store.sync(map));
    EXPECT_TRUE(store.problems().empty());
    EXPECT_EQ(settled(*h, map), after);
}

TEST_F(PackStoreGLTest, TheDiskBudgetRemovesTheLeastRecentlyShownAndRefusesWhatCannotFit) {
    const fs::path dir = fs::path(LOAMAP_TEST_OUTPUT_DIR) / "pack-store-budget";
    fs::remove_all(dir);
    fs::create_directories(dir);
    packHalf((dir / "a.tmp").string(), 7.4242, true);
    ASSERT_FALSE(HasFailure());
    const std::vector<std::uint8_t> pack = bytesOf((dir / "a.tmp").string());
    fs::remove(dir / "a.tmp");
    PackStoreOptions so;
    so.diskBudgetBytes = 2 * pack.size() + 100; // two fit, not three
    auto opened = PackStore::open(dir.string(), so);
    ASSERT_TRUE(opened);
    PackStore &store = **opened;
    ASSERT_TRUE(store.install("one", pack));
    ASSERT_TRUE(store.install("two", pack));
    ASSERT_TRUE(store.install("two", pack)); // an update of a region: no room needed
    EXPECT_EQ(store.regions(), (std::vector<std::string>{"one", "two"}));
    ASSERT_TRUE(store.install("three", pack));
    EXPECT_EQ(store.regions().size(), 2u);
    EXPECT_LE(store.diskBytes(), so.diskBudgetBytes);
    // Bad input: never written.
    EXPECT_FALSE(store.install("../escape", pack));
    const std::vector<std::uint8_t> junk(100, 0x42);
    const auto bad = store.install("junk", junk);
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().describe().find("junk"), std::string::npos) << bad.error().describe();
    std::vector<std::uint8_t> big = pack;
    PackStoreOptions tiny = so;
    tiny.diskBudgetBytes = pack.size() / 2;
    auto small = PackStore::open((dir / "small").string(), tiny);
    ASSERT_TRUE(small);
    EXPECT_FALSE((*small)->install("big", big));
    EXPECT_TRUE((*small)->regions().empty());
}
