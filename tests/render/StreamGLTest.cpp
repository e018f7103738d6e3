// SPDX-License-Identifier: MIT
// Streamed packs through the app's byte source (pack::ByteSource): the manifest read first, the
// tiles as frames need them, from another thread; corrupt bytes never drawn (the source's copy
// discarded and fetched anew), a silent source a clear error in bounded time, a tile that cannot
// be had reported while the rest draws. The sample (© OpenStreetMap contributors, ODbL).
#include "RenderHarness.h"
#include "TestPacks.h"

#include <loamap/MapRenderer.h>
#include <loamap/pack/ByteSource.h>
#include <loamap/pack/PackReader.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <fstream>
#include <mutex>
#include <set>
#include <thread>

using namespace loamap;

namespace {

constexpr int W = 240, H = 180;

class StreamGLTest : public test::GlTest {};

std::vector<std::uint8_t> sampleBytes() {
    std::ifstream in(LOAMAP_SAMPLE_PACK, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// The sample's bytes, answered on a thread of its own; faults on request.
class MemorySource : public pack::ByteSource {
  public:
    explicit MemorySource(std::vector<std::uint8_t> bytes) : mBytes(std::move(bytes)) {}
    ~MemorySource() override {
        for (std::thread &t : mThreads)
            t.join();
    }
    std::string name() const override { return "memory://sample"; }
    void read(std::uint64_t offset, std::uint64_t length, Done done) override {
        ++reads;
        if (silent) return; // never answers (the reader must not wait for ever)
        bool corrupt = false, broken = false;
        {
            std::lock_guard lock(mMutex);
            corrupt = corruptFirst && offset >= mTilesFrom && mCorrupted.insert(offset).second;
            broken = failAt.count(offset) > 0;
        }
        std::lock_guard lock(mMutex);
        mThreads.emplace_back([this, offset, length, corrupt, broken, done = std::move(done)] {
            if (broken) return done(fail(ErrorCode::Io, "HTTP 500", "memory://sample"));
            if (offset > mBytes.size() || length > mBytes.size() - offset)
                return done(fail(ErrorCode::Io, "range outside", "memory://sample"));
            std::vector<std::uint8_t> b(mBytes.begin() + long(offset),
                                        mBytes.begin() + long(offset + length));
            if (corrupt && !b.empty()) b[b.size() / 2] ^= 0x40;
            done(std::move(b));
        });
    }
    void discard(std::uint64_t offset, std::uint64_t) override {
        std::lock_guard lock(mMutex);
        discarded.insert(offset);
    }
    void tilesFrom(std::uint64_t offset) { mTilesFrom = offset; }

    std::atomic<int> reads{0};
    bool silent = false, corruptFirst = false;
    std::set<std::uint64_t> failAt; // ranges that are never had
    std::set<std::uint64_t> discarded;

  private:
    std::vector<std::uint8_t> mBytes;
    std::uint64_t mTilesFrom = 0;
    std::mutex mMutex;
    std::set<std::uint64_t> mCorrupted;
    std::vector<std::thread> mThreads;
};

std::vector<std::uint8_t> settled(tools::Headless &h, MapRenderer &map) {
    h.context.bindTarget();
    const FrameStats st = loamap::testing::inspect(map).renderSettled(W, H);
    EXPECT_TRUE(st.settled);
    return h.context.readRgba();
}

std::uint64_t blobArea(const std::vector<std::uint8_t> &bytes) {
    std::uint64_t at = 0;
    std::memcpy(&at, bytes.data() + 48, 8);
    return at;
}

void look(MapRenderer &map) {
    const auto &b = map.manifest().origin.boundsM;
    map.setCamera(Camera::lookAt(glm::dvec3(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), 0.0), 700.0,
                                 45.0, 30.0));
}

} // namespace

TEST_F(StreamGLTest, AStreamedPackDrawsTheLocalFilesPicture) {
    tools::Headless *h = target(W, H);
    auto local = pack::PackReader::open(LOAMAP_SAMPLE_PACK);
    ASSERT_TRUE(local);
    auto source = std::make_shared<MemorySource>(sampleBytes());
    auto streamed = pack::PackReader::openSource(source);
    ASSERT_TRUE(streamed) << streamed.error().describe();
    EXPECT_TRUE(streamed->streamed());
    EXPECT_FALSE(local->streamed());
    EXPECT_EQ(source->reads, 2); // the header, then the manifest: no tile yet
    EXPECT_EQ(streamed->manifest().tiles.size(), local->manifest().tiles.size());
    EXPECT_EQ(streamed->manifest().features.size(), local->manifest().features.size());
    EXPECT_FALSE(streamed->tileBlob(0)) << "a streamed pack's tiles come through fetchTile";

    auto a = MapRenderer::create(std::make_shared<const pack::PackReader>(std::move(*local)));
    auto b = MapRenderer::create(std::make_shared<const pack::PackReader>(std::move(*streamed)));
    ASSERT_TRUE(a && b);
    look(**a), look(**b);
    const auto want = settled(*h, **a);
    EXPECT_EQ(settled(*h, **b), want);
    EXPECT_GT(source->reads, 2);
    EXPECT_TRUE(source->discarded.empty());
}

TEST_F(StreamGLTest, CorruptBytesAreNeverDrawnButFetchedAnew) {
    tools::Headless *h = target(W, H);
    auto local = MapRenderer::create(test::monaco());
    ASSERT_TRUE(local);
    look(**local);
    const auto want = settled(*h, **local);
    const std::vector<std::uint8_t> bytes = sampleBytes();
    auto source = std::make_shared<MemorySource>(bytes);
    source->corruptFirst = true; // every tile's first read comes back with a flipped bit
    source->tilesFrom(blobArea(bytes));
    auto streamed = pack::PackReader::openSource(source);
    ASSERT_TRUE(streamed);
    auto map = MapRenderer::create(std::make_shared<const pack::PackReader>(std::move(*streamed)));
    ASSERT_TRUE(map);
    int bad = 0;
    (*map)->setTileErrorCallback([&](std::uint32_t, const Error &) { ++bad; });
    look(**map);
    EXPECT_EQ(settled(*h, **map), want);
    EXPECT_EQ(bad, 0);
    EXPECT_FALSE(source->discarded.empty()); // each bad copy was dropped before the refetch
}

TEST_F(StreamGLTest, ATileThatCannotBeHadIsReportedAndTheRestDraws) {
    tools::Headless *h = target(W, H);
    const std::vector<std::uint8_t> bytes = sampleBytes();
    auto source = std::make_shared<MemorySource>(bytes);
    auto streamed = pack::PackReader::openSource(source);
    ASSERT_TRUE(streamed);
    auto pack = std::make_shared<const pack::PackReader>(std::move(*streamed));
    auto map = MapRenderer::create(pack);
    ASSERT_TRUE(map);
    look(**map);
    // Every other tile is never had: those are reported, the rest is drawn.
    for (std::size_t t = 0; t < pack->manifest().tiles.size(); t += 2)
        source->failAt.insert(blobArea(bytes) + pack->manifest().tiles[t].offset);
    std::vector<std::uint32_t> failed;
    std::string why;
    (*map)->setTileErrorCallback(
        [&](std::uint32_t t, const Error &e) { failed.push_back(t), why = e.describe(); });
    h->context.bindTarget();
    const FrameStats st = loamap::testing::inspect(**map).renderComplete(W, H);
    EXPECT_TRUE(st.complete);
    EXPECT_GT(st.tilesResident, 0u);
    ASSERT_FALSE(failed.empty());
    for (const std::uint32_t t : failed)
        EXPECT_EQ(t % 2, 0u) << t;
    EXPECT_NE(why.find("HTTP 500"), std::string::npos) << why;
    EXPECT_NE(why.find("tile "), std::string::npos) << why;
}

TEST_F(StreamGLTest, ASilentSourceIsAClearErrorInBoundedTime) {
    auto source = std::make_shared<MemorySource>(sampleBytes());
    source->silent = true;
    auto r = pack::PackReader::openSource(source, 0.2);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::Io);
    EXPECT_NE(r.error().describe().find("memory://sample"), std::string::npos);
    EXPECT_NE(r.error().describe().find("no answer within"), std::string::npos);
}
