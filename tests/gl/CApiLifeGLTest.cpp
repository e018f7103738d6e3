// SPDX-License-Identifier: MIT
// An app's life through the C API: the context taken away and given back, memory trimmed, and
// the thread rules of loamap.h as an app follows them (a pack opened on a loader thread and
// handed over, the renderer on the render thread while its decoders run, errors per thread).
// The last test runs under TSan too (threads_gl).
#include "CApiSample.h"
#include "render/RenderHarness.h"

#include <loamap/loamap.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace {

constexpr int W = 160, H = 120;

// Frames until loamap_update says the map is at rest; false when it never comes to rest.
bool drawUntilRest(loamap::tools::Headless &h, loamap_renderer *r) {
    h.context.bindTarget();
    for (int i = 0; i < 3000; ++i) {
        if (!loamap_update(r, 1.0 / 60.0)) return true;
        if (loamap_render_frame(r, nullptr) != LOAMAP_OK) {
            ADD_FAILURE() << loamap_last_error();
            return false;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1)); // tiles decode on a worker
    }
    return false;
}

} // namespace

TEST(CApiLifeGLTest, ALostContextDrawsNothingUntilItIsRestoredAndThenTheSameFrame) {
    loamap::tools::Headless *h = loamap::test::sharedHeadless(W, H);
    ASSERT_NE(h, nullptr);
    loamap_renderer *r = loamap::test::sampleRenderer();
    ASSERT_NE(r, nullptr);
    ASSERT_EQ(loamap_resize(r, W, H, 1.0), LOAMAP_OK);
    ASSERT_EQ(loamap_set_camera_look_at(r, 0, 0, 900, 45, 20), LOAMAP_OK);
    ASSERT_TRUE(drawUntilRest(*h, r));
    const std::vector<std::uint8_t> before = h->context.readRgba();

    EXPECT_EQ(loamap_context_lost(nullptr), LOAMAP_ERROR_INVALID_ARGUMENT);
    ASSERT_EQ(loamap_context_lost(r), LOAMAP_OK);
    EXPECT_EQ(loamap_context_lost(r), LOAMAP_OK); // twice: nothing more to forget
    ASSERT_TRUE(h->replaceContext());
    EXPECT_EQ(loamap_update(r, 0.1), 0);
    EXPECT_EQ(loamap_needs_frame(r), 0);
    int complete = 1;
    EXPECT_EQ(loamap_render(r, W, H, &complete), LOAMAP_ERROR_ENVIRONMENT);
    EXPECT_NE(std::string(loamap_last_error()).find("context is lost"), std::string::npos);
    std::uint32_t id = 7;
    EXPECT_EQ(loamap_pick(r, W / 2, H / 2, W, H, &id), LOAMAP_OK);
    EXPECT_EQ(id, 0u);
    EXPECT_EQ(loamap_trim_memory(r, LOAMAP_TRIM_COMPLETE), LOAMAP_OK); // no GL while lost
    ASSERT_EQ(loamap_context_restored(r), LOAMAP_OK) << loamap_last_error();
    EXPECT_EQ(loamap_needs_frame(r), 1);
    ASSERT_TRUE(drawUntilRest(*h, r));
    EXPECT_EQ(h->context.readRgba(), before);

    EXPECT_EQ(loamap_trim_memory(r, 0), LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(loamap_trim_memory(r, 4), LOAMAP_ERROR_INVALID_ARGUMENT);
    for (int level : {LOAMAP_TRIM_LIGHT, LOAMAP_TRIM_MODERATE, LOAMAP_TRIM_COMPLETE}) {
        ASSERT_EQ(loamap_trim_memory(r, level), LOAMAP_OK);
        EXPECT_EQ(loamap_needs_frame(r), 1) << "level " << level;
        ASSERT_TRUE(drawUntilRest(*h, r));
        EXPECT_EQ(h->context.readRgba(), before) << "level " << level;
    }
    loamap_renderer_destroy(r);
}

// loamap.h's thread rules as an app lives them: a loader thread opens the pack and hands it to
// the render thread (here, the test's); the renderer draws there while its decoders run, and
// loses and regains its context, trims its caches and keeps drawing; another thread's failure
// leaves this thread's last error alone.
TEST(CApiLifeGLTest, ThreadRulesAsDocumented) {
    loamap::tools::Headless *h = loamap::test::sharedHeadless(W, H);
    ASSERT_NE(h, nullptr);
    std::promise<loamap_pack *> opened;
    std::thread loader([&] {
        loamap_pack *p = nullptr;
        opened.set_value(loamap_pack_open(LOAMAP_SAMPLE_PACK, &p) == LOAMAP_OK ? p : nullptr);
    });
    loamap_pack *pack = opened.get_future().get();
    loader.join();
    ASSERT_NE(pack, nullptr);
    loamap_renderer *r = nullptr;
    ASSERT_EQ(loamap_renderer_create(pack, &r), LOAMAP_OK) << loamap_last_error();
    ASSERT_EQ(loamap_resize(r, W, H, 1.0), LOAMAP_OK);
    ASSERT_EQ(loamap_set_camera_look_at(r, 0, 0, 1500, 50, 0), LOAMAP_OK);
    ASSERT_NE(loamap_render(r, 0, H, nullptr), LOAMAP_OK);
    const std::string mine = loamap_last_error();
    std::thread other([] {
        loamap_pack *p = nullptr;
        EXPECT_EQ(loamap_pack_open("/nonexistent.loapack", &p), LOAMAP_ERROR_IO);
        EXPECT_NE(std::string(loamap_last_error()).find("nonexistent"), std::string::npos);
    });
    other.join();
    EXPECT_EQ(loamap_last_error(), mine);
    h->context.bindTarget();
    for (int frame = 1; frame <= 120; ++frame) {
        ASSERT_EQ(loamap_rotate(r, 3.0), LOAMAP_OK);
        loamap_update(r, 1.0 / 60.0);
        ASSERT_EQ(loamap_render_frame(r, nullptr), LOAMAP_OK) << loamap_last_error();
        if (frame % 40 == 0) {
            ASSERT_EQ(loamap_context_lost(r), LOAMAP_OK);
            ASSERT_TRUE(h->replaceContext());
            ASSERT_EQ(loamap_context_restored(r), LOAMAP_OK);
            h->context.bindTarget();
        }
        if (frame % 25 == 0) {
            ASSERT_EQ(loamap_trim_memory(r, LOAMAP_TRIM_MODERATE), LOAMAP_OK);
        }
    }
    loamap_renderer_destroy(r);
    loamap_pack_destroy(pack);
}

// Several packs through the C API: a second pack shown with the first (here the sample again,
// at its own place: the same picture drawn twice over itself), removed by its id.
TEST(CApiLifeGLTest, PacksAreAddedAndRemovedById) {
    loamap::tools::Headless *h = loamap::test::sharedHeadless(W, H);
    ASSERT_NE(h, nullptr);
    loamap_renderer *r = loamap::test::sampleRenderer();
    ASSERT_NE(r, nullptr);
    loamap_pack *pack = nullptr;
    ASSERT_EQ(loamap_pack_open(LOAMAP_SAMPLE_PACK, &pack), LOAMAP_OK);
    ASSERT_EQ(loamap_resize(r, W, H, 1.0), LOAMAP_OK);
    ASSERT_EQ(loamap_set_camera_look_at(r, 0, 0, 900, 45, 20), LOAMAP_OK);
    // The city over itself: each enlarged landmark would push its twin aside (one table of
    // every pack's landmarks) and stay there once the twin has gone, as after a camera move.
    ASSERT_EQ(loamap_set_landmarks(r, 0, 0), LOAMAP_OK);
    ASSERT_TRUE(drawUntilRest(*h, r));
    const std::vector<std::uint8_t> alone = h->context.readRgba();
    EXPECT_EQ(loamap_add_pack(nullptr, pack, nullptr), LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(loamap_add_pack(r, nullptr, nullptr), LOAMAP_ERROR_INVALID_ARGUMENT);
    std::uint32_t id = 0;
    ASSERT_EQ(loamap_add_pack(r, pack, &id), LOAMAP_OK) << loamap_last_error();
    loamap_pack_destroy(pack); // the renderer keeps it
    EXPECT_NE(id, 0u);
    EXPECT_EQ(loamap_needs_frame(r), 1);
    EXPECT_EQ(loamap_poi_count_in(r, 1), loamap_poi_count(r)); // the second pack's: the same city
    EXPECT_GT(loamap_poi_count_in(r, 1), 0u);
    EXPECT_EQ(loamap_poi_count_in(r, 2), 0u);
    ASSERT_TRUE(drawUntilRest(*h, r));
    // The same city over itself: every surface drawn twice at the same depth (LEQUAL), so the
    // picture is the one pack's but for where the labels of the two are both placed.
    const std::vector<std::uint8_t> twice = h->context.readRgba();
    int differing = 0;
    for (std::size_t i = 0; i < alone.size(); i += 4)
        differing += alone[i] != twice[i] || alone[i + 1] != twice[i + 1];
    EXPECT_LT(differing, int(alone.size() / 4 / 10));
    EXPECT_EQ(loamap_remove_pack(r, id + 1), LOAMAP_ERROR_INVALID_ARGUMENT);
    ASSERT_EQ(loamap_remove_pack(r, id), LOAMAP_OK);
    EXPECT_EQ(loamap_remove_pack(r, id), LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(loamap_poi_count_in(r, 1), 0u);
    ASSERT_TRUE(drawUntilRest(*h, r));
    EXPECT_EQ(h->context.readRgba(), alone);
    loamap_renderer_destroy(r);
}

namespace {

// An app's I/O for loamap_pack_open_stream: the sample's bytes, each read answered on a thread
// of its own (as a network callback would be); `failEvery` > 0 fails every n-th read.
struct AppIo {
    std::vector<std::uint8_t> bytes;
    std::mutex mutex;
    std::vector<std::thread> threads;
    int reads = 0, failEvery = 0;
    ~AppIo() {
        for (std::thread &t : threads)
            t.join();
    }
    static void read(void *user, uint64_t offset, uint64_t length, loamap_read *req) {
        auto *io = static_cast<AppIo *>(user);
        std::lock_guard lock(io->mutex);
        const bool fails = io->failEvery > 0 && ++io->reads % io->failEvery == 0;
        io->threads.emplace_back([io, offset, length, req, fails] {
            if (fails || offset + length > io->bytes.size())
                return loamap_read_done(req, LOAMAP_ERROR_IO, nullptr, 0, "HTTP 503 from the app");
            loamap_read_done(req, LOAMAP_OK, io->bytes.data() + offset, std::size_t(length),
                             nullptr);
        });
    }
};

} // namespace

TEST(CApiLifeGLTest, APackStreamedThroughTheAppsReadsDrawsAsTheFile) {
    loamap::tools::Headless *h = loamap::test::sharedHeadless(W, H);
    ASSERT_NE(h, nullptr);
    AppIo io;
    std::ifstream in(LOAMAP_SAMPLE_PACK, std::ios::binary);
    io.bytes.assign(std::istreambuf_iterator<char>(in), {});
    loamap_pack *pack = nullptr;
    EXPECT_EQ(loamap_pack_open_stream(nullptr, &io, "x", 5.0, &pack),
              LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(loamap_pack_open_stream(AppIo::read, &io, "x", 0.0, &pack),
              LOAMAP_ERROR_INVALID_ARGUMENT);
    ASSERT_EQ(loamap_pack_open_stream(AppIo::read, &io, "app://sample", 5.0, &pack), LOAMAP_OK)
        << loamap_last_error();
    loamap_renderer *streamed = nullptr;
    ASSERT_EQ(loamap_renderer_create(pack, &streamed), LOAMAP_OK);
    loamap_pack_destroy(pack);
    loamap_renderer *local = loamap::test::sampleRenderer();
    ASSERT_NE(local, nullptr);
    for (loamap_renderer *r : {local, streamed}) {
        ASSERT_EQ(loamap_resize(r, W, H, 1.0), LOAMAP_OK);
        ASSERT_EQ(loamap_set_camera_look_at(r, 0, 0, 900, 45, 20), LOAMAP_OK);
    }
    ASSERT_TRUE(drawUntilRest(*h, local));
    const std::vector<std::uint8_t> want = h->context.readRgba();
    ASSERT_TRUE(drawUntilRest(*h, streamed));
    EXPECT_EQ(h->context.readRgba(), want);
    loamap_renderer_destroy(local);
    loamap_renderer_destroy(streamed);
    // A failing read while opening is a clear error naming the app's source.
    AppIo failing;
    failing.bytes = io.bytes, failing.failEvery = 1;
    EXPECT_EQ(loamap_pack_open_stream(AppIo::read, &failing, "app://down", 5.0, &pack),
              LOAMAP_ERROR_IO);
    EXPECT_NE(std::string(loamap_last_error()).find("HTTP 503 from the app"), std::string::npos)
        << loamap_last_error();
}

TEST(CApiLifeGLTest, AStoreShowsItsRegionsOnARenderer) {
    loamap::tools::Headless *h = loamap::test::sharedHeadless(W, H);
    ASSERT_NE(h, nullptr);
    const std::string folder = std::string(LOAMAP_TEST_OUTPUT_DIR) + "/capi-store";
    std::filesystem::remove_all(folder);
    loamap_store *store = nullptr;
    EXPECT_EQ(loamap_store_open(nullptr, 0, 0, &store), LOAMAP_ERROR_INVALID_ARGUMENT);
    ASSERT_EQ(loamap_store_open(folder.c_str(), 0, 0, &store), LOAMAP_OK) << loamap_last_error();
    std::ifstream in(LOAMAP_SAMPLE_PACK, std::ios::binary);
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
    const std::vector<std::uint8_t> junk(64, 7);
    EXPECT_NE(loamap_store_install(store, "junk", junk.data(), junk.size()), LOAMAP_OK);
    EXPECT_NE(std::string(loamap_last_error()).find("junk"), std::string::npos);
    ASSERT_EQ(loamap_store_install(store, "copy", bytes.data(), bytes.size()), LOAMAP_OK)
        << loamap_last_error();
    loamap_renderer *r = loamap::test::sampleRenderer(); // the same city, from the build folder
    ASSERT_NE(r, nullptr);
    ASSERT_EQ(loamap_resize(r, W, H, 1.0), LOAMAP_OK);
    int changed = -1;
    ASSERT_EQ(loamap_store_sync(store, r, &changed), LOAMAP_OK) << loamap_last_error();
    EXPECT_EQ(changed, 1); // the copy is within reach: shown
    ASSERT_EQ(loamap_store_sync(store, r, &changed), LOAMAP_OK);
    EXPECT_EQ(changed, 0);
    EXPECT_TRUE(drawUntilRest(*h, r));
    loamap_renderer_destroy(r);
    loamap_store_destroy(store);
}
