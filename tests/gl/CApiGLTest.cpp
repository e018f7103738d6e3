// SPDX-License-Identifier: MIT
// The C API end to end (the header is also compiled as C by capi_c_check.c).
#include "CApiSample.h"
#include "capi/CApi.h"
#include "render/RenderHarness.h"

#include <loamap/Geodesy.h>
#include <loamap/loamap.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fcntl.h>
#include <fstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

extern "C" int loamap_c_header_check(void);

TEST(CApiGLTest, HeaderCompilesAsC) { EXPECT_EQ(loamap_c_header_check(), 0); }

TEST(CApiGLTest, OpenRenderPickDestroy) {
    constexpr int W = 128, H = 96;
    loamap::tools::Headless *h = loamap::test::sharedHeadless(W, H);
    ASSERT_NE(h, nullptr);
    loamap_pack *pack = nullptr;
    EXPECT_EQ(loamap_pack_open("/nonexistent.loapack", &pack), LOAMAP_ERROR_IO);
    EXPECT_EQ(pack, nullptr);
    EXPECT_NE(std::string(loamap_last_error()).find("/nonexistent.loapack"), std::string::npos);

    ASSERT_EQ(loamap_pack_open(LOAMAP_SAMPLE_PACK, &pack), LOAMAP_OK) << loamap_last_error();
    uint32_t loas = 0;
    double lat = 0, lon = 0;
    ASSERT_EQ(loamap_pack_info(pack, &loas, &lat, &lon), LOAMAP_OK);
    EXPECT_GE(loas, 3u); // buildings, blocks and districts: the LOAs a camera sees
    EXPECT_NEAR(lat, 43.74, 0.05);
    loamap_renderer *r = nullptr;
    ASSERT_EQ(loamap_renderer_create(pack, &r), LOAMAP_OK) << loamap_last_error();
    loamap_pack_destroy(pack); // the renderer keeps what it needs

    EXPECT_EQ(loamap_set_camera_look_at(r, 0, 0, -5, 45, 0), LOAMAP_ERROR_INVALID_ARGUMENT);
    ASSERT_EQ(loamap_set_camera_look_at(r, 0, 0, 600, 60, 0), LOAMAP_OK);
    EXPECT_EQ(loamap_set_transition(r, 7), LOAMAP_ERROR_INVALID_ARGUMENT); // not UB: refused
    EXPECT_EQ(loamap_set_view(r, -1, 0.0, 0.0), LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(loamap_set_transition(r, LOAMAP_TRANSITION_VERTICAL), LOAMAP_OK);
    h->context.bindTarget();
    int complete = 0;
    for (int i = 0; i < 5000 && !complete; ++i) {
        ASSERT_EQ(loamap_render(r, W, H, &complete), LOAMAP_OK);
        if (!complete)
            std::this_thread::sleep_for(std::chrono::milliseconds(1)); // tiles decode on a worker
    }
    EXPECT_EQ(complete, 1);
    uint32_t id = 12345;
    ASSERT_EQ(loamap_pick(r, W / 2, H / 2, W, H, &id), LOAMAP_OK);
    EXPECT_NE(id, 0u); // the city centre is under the look-at point
    const uint32_t centre = id;
    // Picking changes nothing: the same pixel gives the same id again, and outside the
    // viewport there is nothing.
    ASSERT_EQ(loamap_pick(r, W / 2, H / 2, W, H, &id), LOAMAP_OK);
    EXPECT_EQ(id, centre);
    ASSERT_EQ(loamap_pick(r, W, H / 2, W, H, &id), LOAMAP_OK);
    EXPECT_EQ(id, 0u);
    EXPECT_EQ(loamap_pick(r, 0, 0, W, H, nullptr), LOAMAP_ERROR_INVALID_ARGUMENT);

    // Geodetic camera: 600 m above the pack origin looking straight down sees the ground point
    // of the look-at camera, (0, 0), at its centre: a feature is there too.
    ASSERT_EQ(loamap_set_camera_geodetic(r, lat, lon, 600.0, 90.0, 0.0), LOAMAP_OK);
    id = 0;
    ASSERT_EQ(loamap_pick(r, W / 2, H / 2, W, H, &id), LOAMAP_OK);
    EXPECT_NE(id, 0u);
    EXPECT_EQ(loamap_set_camera_geodetic(r, 95.0, lon, 500.0, 90.0, 0.0),
              LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(loamap_render(nullptr, W, H, nullptr), LOAMAP_ERROR_INVALID_ARGUMENT);
    loamap_renderer_destroy(r);
}

TEST(CApiGLTest, RoutesLensesAndTaskLandmarks) {
    constexpr int W = 128, H = 96;
    ASSERT_NE(loamap::test::sharedHeadless(W, H), nullptr);
    loamap_renderer *r = loamap::test::sampleRenderer();
    ASSERT_NE(r, nullptr);
    // The built-in router, by car, across the city; then errors leave the route unchanged.
    double length = 0.0;
    ASSERT_EQ(loamap_route_between(r, 43.7330, 7.4190, 43.7440, 7.4290, 0, &length), LOAMAP_OK)
        << loamap_last_error();
    EXPECT_GT(length, 1500.0);
    EXPECT_LT(length, 3000.0);
    // Its choreme, switched on from C: the route's ends, corners joined by arcs.
    EXPECT_EQ(loamap_set_choremes(r, 1), LOAMAP_OK);
    std::size_t routeCount = 0, count = 0;
    ASSERT_EQ(loamap_get_route(r, nullptr, 0, &routeCount), LOAMAP_OK);
    ASSERT_EQ(loamap_get_choreme(r, nullptr, 0, &count), LOAMAP_OK);
    ASSERT_GE(count, 2u);
    std::vector<double> route(2 * routeCount), choreme(2 * count);
    ASSERT_EQ(loamap_get_route(r, route.data(), routeCount, &routeCount), LOAMAP_OK);
    ASSERT_EQ(loamap_get_choreme(r, choreme.data(), count, &count), LOAMAP_OK);
    for (int k : {0, 1}) {
        EXPECT_NEAR(choreme[std::size_t(k)], route[std::size_t(k)], 1e-6);
        EXPECT_NEAR(choreme[2 * count - 2 + std::size_t(k)],
                    route[2 * routeCount - 2 + std::size_t(k)], 1e-6);
    }
    EXPECT_EQ(loamap_get_choreme(r, nullptr, 3, &count), LOAMAP_ERROR_INVALID_ARGUMENT);
    // Depth cues from C: the sun's shadows on, a mode out of range refused.
    EXPECT_EQ(loamap_set_depth_cues(r, LOAMAP_DEPTH_CUES_SHADOWS), LOAMAP_OK);
    EXPECT_EQ(loamap_set_depth_cues(r, 3), LOAMAP_ERROR_INVALID_ARGUMENT);
    std::vector<char> json(1 << 16);
    ASSERT_EQ(loamap_get_options_json(r, json.data(), json.size(), nullptr), LOAMAP_OK);
    EXPECT_NE(std::string(json.data()).find("\"depth_cues\": \"shadows\""), std::string::npos);
    EXPECT_EQ(loamap_render(r, W, H, nullptr), LOAMAP_OK) << loamap_last_error();
    EXPECT_EQ(loamap_route_between(r, 43.70, 7.30, 43.7440, 7.4290, 0, nullptr),
              LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(loamap_last_error()).find("from the nearest usable road"),
              std::string::npos)
        << loamap_last_error();
    // An external router's geometry by latitude/longitude.
    const double line[] = {43.7330, 7.4190, 43.7384, 7.4246, 43.7440, 7.4290};
    EXPECT_EQ(loamap_set_route(r, line, 3), LOAMAP_OK) << loamap_last_error();
    EXPECT_EQ(loamap_set_route(r, line, 1), LOAMAP_ERROR_INVALID_ARGUMENT);
    const double far[] = {43.7330, 7.4190, 44.5, 7.4290};
    EXPECT_EQ(loamap_set_route(r, far, 2), LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(loamap_last_error()).find("outside the pack"), std::string::npos);
    EXPECT_EQ(loamap_set_route(r, nullptr, 2), LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(loamap_set_corridor(r, 1, 60.0), LOAMAP_OK);
    // Lenses: add, move, remove; a bad one is refused with its reason.
    const double ring[] = {0, 0, 200, 0, 200, 200};
    loamap_lens lens{LOAMAP_LENS_POLYGON, 0, 0, 0, 0, ring, 3, 0, 0, 0, 5, 20.0};
    uint32_t id = 0;
    ASSERT_EQ(loamap_add_lens(r, &lens, &id), LOAMAP_OK) << loamap_last_error();
    lens.offset_x = 100.0;
    EXPECT_EQ(loamap_update_lens(r, id, &lens), LOAMAP_OK);
    lens.loa = 99;
    EXPECT_EQ(loamap_update_lens(r, id, &lens), LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(loamap_last_error()).find("LOA 99"), std::string::npos);
    lens.shape = 7;
    EXPECT_EQ(loamap_add_lens(r, &lens, &id), LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(loamap_remove_lens(r, id), LOAMAP_OK);
    EXPECT_EQ(loamap_remove_lens(r, id), LOAMAP_ERROR_INVALID_ARGUMENT);
    loamap_lens camera{LOAMAP_LENS_CIRCLE, 1, 0, 0, 150.0, nullptr, 0, 0, 0, 0, 0, 0.0};
    EXPECT_EQ(loamap_add_lens(r, &camera, &id), LOAMAP_OK);
    EXPECT_EQ(loamap_set_lens_cut(r, 1), LOAMAP_OK);
    const double gps[] = {100.0, 50.0, 0.0};
    EXPECT_EQ(loamap_set_lod_reference(r, LOAMAP_LOD_FOCUS, gps), LOAMAP_OK);
    EXPECT_EQ(loamap_set_lod_reference(r, 5, nullptr), LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(loamap_set_landmark(r, 0, 0, NAN, NAN, NAN), LOAMAP_OK);
    EXPECT_EQ(loamap_set_landmark(r, 1, 1, 5.0, 300.0, 2000.0), LOAMAP_OK);
    EXPECT_EQ(loamap_set_landmark(r, 1000000, 1, NAN, NAN, NAN), LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(loamap_set_landmark(r, 1, 1, NAN, 300.0, 100.0), LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(loamap_set_route_boost(r, 150.0), LOAMAP_OK);
    EXPECT_EQ(loamap_set_labels(r, 1, 16.0, 2.0), LOAMAP_OK);
    EXPECT_EQ(loamap_set_labels(r, 1, 1000.0, 0.0), LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(loamap_last_error()).find("label options"), std::string::npos);
    const float ink[4] = {0.1f, 0.1f, 0.4f, 1.0f}, paper[4] = {1.0f, 1.0f, 0.9f, 0.8f};
    EXPECT_EQ(loamap_set_label_style(r, ink, paper, 3.0), LOAMAP_OK);
    EXPECT_EQ(loamap_set_label_style(r, nullptr, nullptr, -1.0), LOAMAP_OK);
    const float bad[4] = {2.0f, 0.0f, 0.0f, 1.0f};
    EXPECT_EQ(loamap_set_label_style(r, bad, nullptr, 1.0), LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(loamap_set_label_style(r, nullptr, nullptr, 50.0), LOAMAP_ERROR_INVALID_ARGUMENT);
    // All of it renders.
    ASSERT_EQ(loamap_set_camera_look_at(r, 0, 0, 2000, 60, 0), LOAMAP_OK);
    int complete = 0;
    for (int i = 0; i < 5000 && !complete; ++i) {
        ASSERT_EQ(loamap_render(r, W, H, &complete), LOAMAP_OK);
        if (!complete) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    EXPECT_EQ(complete, 1);
    EXPECT_EQ(loamap_clear_route(r), LOAMAP_OK);
    loamap_renderer_destroy(r);
}

// The frame loop: render on demand, gestures, the view, limits; and a pack opened
// from a range of a larger file (the Android APK path).
TEST(CApiGLTest, FrameLoopRendersOnDemandAndGesturesMoveTheView) {
    constexpr int W = 160, H = 120;
    loamap::tools::Headless *h = loamap::test::sharedHeadless(W, H);
    ASSERT_NE(h, nullptr);
    loamap_pack *pack = nullptr;
    ASSERT_EQ(loamap_pack_open(LOAMAP_SAMPLE_PACK, &pack), LOAMAP_OK) << loamap_last_error();
    loamap_renderer *r = nullptr;
    ASSERT_EQ(loamap_renderer_create(pack, &r), LOAMAP_OK) << loamap_last_error();
    EXPECT_EQ(loamap_pan_begin(r, 10, 10), LOAMAP_ERROR_INVALID_ARGUMENT); // before resize
    EXPECT_EQ(loamap_render_frame(r, nullptr), LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(loamap_resize(r, W, H, 0.0), LOAMAP_ERROR_INVALID_ARGUMENT);
    ASSERT_EQ(loamap_resize(r, W, H, 1.0), LOAMAP_OK);
    ASSERT_EQ(loamap_set_camera_look_at(r, 0, 0, 800, 50, 0), LOAMAP_OK);
    EXPECT_EQ(loamap_update(nullptr, 0.1), 0);
    EXPECT_EQ(loamap_update(r, -1.0), 0);
    // Draw while asked to; it comes to rest within 10 s of app time.
    int frames = 0;
    h->context.bindTarget();
    for (int i = 0; i < 600 && loamap_update(r, 1.0 / 60.0); ++i) {
        ASSERT_EQ(loamap_render_frame(r, nullptr), LOAMAP_OK);
        ++frames;
        std::this_thread::sleep_for(std::chrono::milliseconds(1)); // tiles decode on a worker
    }
    EXPECT_GT(frames, 0);
    EXPECT_EQ(loamap_update(r, 1.0 / 60.0), 0) << "the map never came to rest";
    EXPECT_EQ(loamap_needs_frame(r), 0);
    // The ground under the viewport's centre is the look-at; above the horizon is the sky.
    double gx = 1e9, gy = 1e9;
    ASSERT_EQ(loamap_ground_at(r, W / 2.0, H / 2.0, &gx, &gy, nullptr), LOAMAP_OK)
        << loamap_last_error();
    EXPECT_NEAR(gx, 0.0, 20.0);
    EXPECT_NEAR(gy, 0.0, 20.0);
    ASSERT_EQ(loamap_set_camera_look_at(r, 0, 0, 800, 5, 0), LOAMAP_OK);
    EXPECT_EQ(loamap_ground_at(r, W / 2.0, 0.0, &gx, &gy, nullptr), LOAMAP_ERROR_INVALID_ARGUMENT);
    ASSERT_EQ(loamap_set_camera_look_at(r, 0, 0, 800, 50, 0), LOAMAP_OK);
    for (int i = 0; i < 600 && loamap_update(r, 1.0 / 60.0); ++i)
        ASSERT_EQ(loamap_render_frame(r, nullptr), LOAMAP_OK);
    // A pan moves the look-at and asks for frames again.
    double x0 = 0, y0 = 0, d0 = 0;
    ASSERT_EQ(loamap_get_view(r, &x0, &y0, &d0, nullptr, nullptr), LOAMAP_OK);
    ASSERT_EQ(loamap_pan_begin(r, W / 2.0, H / 2.0), LOAMAP_OK);
    ASSERT_EQ(loamap_pan_move(r, W / 2.0 + 30, H / 2.0), LOAMAP_OK);
    EXPECT_EQ(loamap_update(r, 1.0 / 60.0), 1);
    ASSERT_EQ(loamap_pan_end(r), LOAMAP_OK);
    double x1 = 0, y1 = 0;
    ASSERT_EQ(loamap_get_view(r, &x1, &y1, nullptr, nullptr, nullptr), LOAMAP_OK);
    EXPECT_LT(x1, x0 - 5.0); // dragging right moves the map right: the look-at goes west
    EXPECT_EQ(loamap_zoom_at(r, W / 2.0, H / 2.0, 2.0), LOAMAP_OK);
    double d1 = 0, pitch = 0, heading = 0;
    ASSERT_EQ(loamap_get_view(r, nullptr, nullptr, &d1, &pitch, &heading), LOAMAP_OK);
    EXPECT_NEAR(d1, d0 / 2.0, 1e-6 * d0);
    EXPECT_EQ(loamap_zoom_at(r, 0, 0, 0.0), LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(loamap_rotate(r, 30.0), LOAMAP_OK);
    EXPECT_EQ(loamap_tilt(r, 100.0), LOAMAP_OK);
    ASSERT_EQ(loamap_get_view(r, nullptr, nullptr, nullptr, &pitch, &heading), LOAMAP_OK);
    EXPECT_DOUBLE_EQ(pitch, 90.0);
    EXPECT_NEAR(heading, 30.0, 1e-9);
    EXPECT_EQ(loamap_set_camera_limits(r, 100.0, 50.0, 0.0, 90.0), LOAMAP_ERROR_INVALID_ARGUMENT);
    ASSERT_EQ(loamap_set_camera_limits(r, 500.0, 5000.0, 20.0, 70.0), LOAMAP_OK);
    ASSERT_EQ(loamap_get_view(r, nullptr, nullptr, &d1, &pitch, nullptr), LOAMAP_OK);
    EXPECT_DOUBLE_EQ(d1, 500.0);
    EXPECT_DOUBLE_EQ(pitch, 70.0);
    // A flight animates: frames until it lands, then rest.
    ASSERT_EQ(loamap_fly_to(r, 300, 200, 1500, 45, 90, 1.0), LOAMAP_OK);
    EXPECT_EQ(loamap_fly_to(r, 0, 0, -1, 45, 0, 1.0), LOAMAP_ERROR_INVALID_ARGUMENT);
    for (int i = 0; i < 70; ++i)
        EXPECT_EQ(loamap_update(r, 1.0 / 60.0), 1) << i;
    double x2 = 0, y2 = 0;
    ASSERT_EQ(loamap_get_view(r, &x2, &y2, &d1, nullptr, &heading), LOAMAP_OK);
    EXPECT_NEAR(x2, 300.0, 1e-6);
    EXPECT_NEAR(d1, 1500.0, 1e-6);
    EXPECT_EQ(loamap_stop_animation(r), LOAMAP_OK);
    loamap_renderer_destroy(r);
    loamap_pack_destroy(pack);
}

TEST(CApiGLTest, APackOpensFromARangeOfALargerFile) {
    std::ifstream in(LOAMAP_SAMPLE_PACK, std::ios::binary);
    ASSERT_TRUE(in);
    const std::string packBytes((std::istreambuf_iterator<char>(in)), {});
    const std::string path = std::string(LOAMAP_TEST_OUTPUT_DIR) + "/apk-like.bin";
    {
        std::ofstream out(path, std::ios::binary);
        out << std::string(5001, 'x') << packBytes << std::string(100, 'y');
    }
    const int fd = ::open(path.c_str(), O_RDONLY);
    ASSERT_GE(fd, 0);
    loamap_pack *pack = nullptr;
    ASSERT_EQ(loamap_pack_open_fd(fd, 5001, int64_t(packBytes.size()), "apk-like", &pack),
              LOAMAP_OK)
        << loamap_last_error();
    uint32_t loas = 0;
    ASSERT_EQ(loamap_pack_info(pack, &loas, nullptr, nullptr), LOAMAP_OK);
    EXPECT_GE(loas, 3u); // buildings, blocks and districts: the LOAs a camera sees
    loamap_pack_destroy(pack);
    EXPECT_NE(loamap_pack_open_fd(fd, 5000, int64_t(packBytes.size()), "apk-like", &pack),
              LOAMAP_OK); // one byte off: not a pack
    EXPECT_EQ(pack, nullptr);
    EXPECT_EQ(loamap_pack_open_fd(fd, 5001, int64_t(packBytes.size()) + 200, "apk-like", &pack),
              LOAMAP_ERROR_IO);
    EXPECT_NE(std::string(loamap_last_error()).find("outside the file"), std::string::npos);
    EXPECT_EQ(loamap_pack_open_fd(-1, 0, 10, nullptr, &pack), LOAMAP_ERROR_INVALID_ARGUMENT);
    ::close(fd);
}

TEST(CApiGLTest, ALocationFollowsTheRouteWithItsManeuvers) {
    constexpr int W = 64, H = 48;
    ASSERT_NE(loamap::test::sharedHeadless(W, H), nullptr);
    loamap_renderer *r = loamap::test::sampleRenderer();
    ASSERT_NE(r, nullptr);
    int valid = 1;
    ASSERT_EQ(loamap_get_location(r, &valid, nullptr, nullptr, nullptr, nullptr), LOAMAP_OK);
    EXPECT_EQ(valid, 0) << "no fix yet";
    ASSERT_EQ(loamap_route_between(r, 43.7330, 7.4190, 43.7440, 7.4290, 0, nullptr), LOAMAP_OK)
        << loamap_last_error();
    const size_t n = loamap_maneuver_count(r);
    ASSERT_GE(n, 3u) << "depart, some turns, arrive";
    loamap_maneuver first{}, last{};
    ASSERT_EQ(loamap_get_maneuver(r, 0, &first), LOAMAP_OK);
    ASSERT_EQ(loamap_get_maneuver(r, n - 1, &last), LOAMAP_OK);
    EXPECT_STREQ(first.type, "depart");
    EXPECT_STREQ(last.type, "arrive");
    EXPECT_EQ(loamap_get_maneuver(r, n, &last), LOAMAP_ERROR_INVALID_ARGUMENT);
    // A fix at the start of the route, then one at its second maneuver: progress moves on.
    const loamap_renderer *cr = r;
    loamap_maneuver second{};
    ASSERT_EQ(loamap_get_maneuver(cr, 1, &second), LOAMAP_OK);
    ASSERT_EQ(loamap_set_location(r, 43.7330, 7.4190, NAN, 0.0, 5.0, NAN), LOAMAP_OK)
        << loamap_last_error();
    loamap_progress p{};
    ASSERT_EQ(loamap_route_progress(r, &p), LOAMAP_OK);
    EXPECT_EQ(p.valid, 1);
    EXPECT_EQ(p.off_route, 0);
    EXPECT_LT(p.travelled_m, 50.0);
    EXPECT_EQ(p.next_maneuver, 1);
    EXPECT_NEAR(p.to_next_m, second.distance_m - p.travelled_m, 30.0);
    double x = 0.0, y = 0.0;
    int stale = 1;
    ASSERT_EQ(loamap_get_location(r, &valid, &x, &y, nullptr, &stale), LOAMAP_OK);
    EXPECT_EQ(valid, 1);
    EXPECT_EQ(stale, 0);
    // Out of range is refused; a fix far outside the pack is accepted and leaves the route.
    EXPECT_EQ(loamap_set_location(r, 91.0, 7.4, NAN, 0.0, 5.0, NAN), LOAMAP_ERROR_INVALID_ARGUMENT);
    for (int k = 0; k < 3; ++k)
        EXPECT_EQ(loamap_set_location(r, 43.80, 7.50, NAN, 0.0, 5.0, NAN), LOAMAP_OK);
    ASSERT_EQ(loamap_route_progress(r, &p), LOAMAP_OK);
    EXPECT_EQ(p.off_route, 1);
    EXPECT_EQ(loamap_clear_location(r), LOAMAP_OK);
    ASSERT_EQ(loamap_get_location(r, &valid, nullptr, nullptr, nullptr, nullptr), LOAMAP_OK);
    EXPECT_EQ(valid, 0);
    loamap_renderer_destroy(r);
}

TEST(CApiGLTest, ADriveReplayedCourseUpKeepsThePuckAtItsPointAndFacesTheRoute) {
    // A car route across the sample; fixes at 1 Hz along it at 10 m/s with ±5 m noise, replayed
    // at 30 frames a second with the follow camera course up.
    constexpr int W = 320, H = 240;
    ASSERT_NE(loamap::test::sharedHeadless(W, H), nullptr);
    loamap_renderer *r = loamap::test::sampleRenderer();
    ASSERT_NE(r, nullptr);
    ASSERT_EQ(loamap_resize(r, W, H, 1.0), LOAMAP_OK);
    ASSERT_EQ(loamap_route_between(r, 43.7330, 7.4190, 43.7440, 7.4290, 0, nullptr), LOAMAP_OK)
        << loamap_last_error();
    ASSERT_EQ(loamap_set_follow(r, LOAMAP_FOLLOW_COURSE_UP, 300.0, 50.0, 0.7), LOAMAP_OK);
    const std::vector<glm::dvec2> route = r->map->route();
    std::vector<double> along(route.size(), 0.0);
    for (std::size_t i = 1; i < route.size(); ++i)
        along[i] = along[i - 1] + glm::distance(route[i - 1], route[i]);
    const auto at = [&](double d) {
        std::size_t i = 1;
        while (i + 1 < route.size() && along[i] < d)
            ++i;
        const double len = along[i] - along[i - 1];
        return len > 0 ? route[i - 1] + (route[i] - route[i - 1]) * ((d - along[i - 1]) / len)
                       : route[i];
    };
    std::vector<double> turnsAt; // the route's maneuvers, along it
    for (const loamap::Maneuver &m : r->map->maneuvers())
        turnsAt.push_back(along[m.point]);
    const auto &o = r->origin;
    const auto latLonOf = [&](glm::dvec2 p) { return loamap::test::latLonOf(o, p); };
    std::uint64_t seed = 3;
    const auto noise = [&] {
        seed = seed * 6364136223846793005ull + 1442695040888963407ull;
        return (double((seed >> 11) % 10001) / 10000.0 * 2.0 - 1.0) * 5.0;
    };
    double worstPx = 0.0, worstHeading = 0.0;
    int checkedHeadings = 0;
    const double speed = 10.0, total = along.back();
    for (int frame = 0; frame < int(total / speed * 30.0); ++frame) {
        const double t = frame / 30.0;
        if (frame % 30 == 0) {
            const glm::dvec2 p = at(speed * t) + glm::dvec2(noise(), noise());
            const glm::dvec2 ll = latLonOf(p);
            ASSERT_EQ(loamap_set_location(r, ll.x, ll.y, NAN, speed, 5.0, NAN), LOAMAP_OK)
                << loamap_last_error();
        }
        loamap_update(r, 1.0 / 30.0);
        if (t < 1.0) continue;
        const loamap::ShownLocation s = r->map->location();
        ASSERT_TRUE(s.valid);
        const loamap::Camera cam = r->controller.camera();
        const glm::dvec3 px = r->map->viewProbe().toScreen(
            cam, glm::dvec3(s.positionM, r->map->groundHeight(s.positionM)), {W, H});
        worstPx = std::max(worstPx, glm::distance(glm::dvec2(px), glm::dvec2(0.5 * W, 0.7 * H)));
        // On straight parts (the route's bearing the same within 5 deg from 40 m back to 40 m
        // on, no maneuver there), the camera faces the route.
        const loamap::RouteProgress p = r->map->routeProgress();
        const auto bearing = [&](double d) {
            const glm::dvec2 v = at(d + 10.0) - at(d);
            return glm::degrees(std::atan2(v.x, v.y));
        };
        bool straight = t > 3.0;
        for (double d = p.travelledM - 40.0; d <= p.travelledM + 40.0; d += 10.0)
            straight = straight &&
                       std::abs(std::remainder(bearing(d) - bearing(p.travelledM), 360.0)) < 5.0;
        for (const double m : turnsAt)
            straight = straight && std::abs(m - p.travelledM) > 60.0;
        if (!straight) continue;
        const double off =
            std::abs(std::remainder(r->controller.view().headingDeg - p.bearingDeg, 360.0));
        worstHeading = std::max(worstHeading, off);
        ++checkedHeadings;
    }
    EXPECT_LE(worstPx, 12.0) << "the puck stays at its screen point";
    EXPECT_GT(checkedHeadings, 30);
    EXPECT_LE(worstHeading, 10.0) << "course up faces the route on straight parts";
    // A gesture leaves follow mode; the camera then stays.
    ASSERT_EQ(loamap_pan_begin(r, 100, 100), LOAMAP_OK);
    ASSERT_EQ(loamap_pan_end(r), LOAMAP_OK);
    EXPECT_FALSE(r->controller.following());
    EXPECT_EQ(loamap_recenter(r), LOAMAP_OK);
    EXPECT_TRUE(r->controller.following());
    EXPECT_EQ(loamap_set_follow(r, 7, 0, 0, 0), LOAMAP_ERROR_INVALID_ARGUMENT);
    loamap_renderer_destroy(r);
}
