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
#include <future>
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
        if (loamap_render_frame(r, nullptr) != LOAMAP_OK) return false;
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
