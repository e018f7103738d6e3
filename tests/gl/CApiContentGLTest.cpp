// SPDX-License-Identifier: MIT
// The C API's map content: a marker added at a street corner by latitude and longitude is
// drawn there in every view and picks as the marker; feature and POI records; the
// attribution; rectangle queries; refusals.
#include "CApiSample.h"
#include "capi/CApi.h"
#include "render/RenderHarness.h"

#include <loamap/loamap.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <string>
#include <thread>

namespace {

constexpr int W = 640, H = 480;

void renderComplete(loamap_renderer *r) {
    int complete = 0;
    for (int i = 0; i < 5000 && !complete; ++i) {
        ASSERT_EQ(loamap_render(r, W, H, &complete), LOAMAP_OK);
        if (!complete) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ASSERT_EQ(complete, 1);
}

} // namespace

TEST(CApiContentGLTest, AMarkerAtAStreetCornerIsDrawnThereInEveryViewAndPicksAsTheMarker) {
    loamap::tools::Headless *h = loamap::test::sharedHeadless(W, H);
    ASSERT_NE(h, nullptr);
    loamap_renderer *r = loamap::test::sampleRenderer();
    ASSERT_NE(r, nullptr);
    ASSERT_EQ(loamap_resize(r, W, H, 1.0), LOAMAP_OK);
    // A junction of the road network (a node on three roads) near the origin.
    const loamap::pack::Manifest &m = r->map->manifest();
    std::map<std::uint32_t, int> uses;
    for (const auto &road : m.roads.roads)
        for (std::uint32_t n : road.nodes)
            uses[n]++;
    glm::dvec2 corner(1e9);
    for (const auto &[n, k] : uses) {
        const glm::dvec2 p(m.roads.nodesM[n][0], m.roads.nodesM[n][1]);
        if (k >= 3 && glm::length(p) < glm::length(corner)) corner = p;
    }
    ASSERT_LT(glm::length(corner), 1000.0);
    const glm::dvec2 ll = loamap::test::latLonOf(m.origin, corner);
    std::vector<std::uint8_t> pin(20 * 28 * 4);
    for (std::size_t i = 0; i < pin.size(); i += 4)
        pin[i] = 20, pin[i + 1] = 40, pin[i + 2] = 220, pin[i + 3] = 255; // blue, premultiplied
    ASSERT_EQ(loamap_add_marker(r, 42, ll.x, ll.y, pin.data(), 20, 28, 0.5, 1.0, "Pick-up", 5, 0),
              LOAMAP_OK)
        << loamap_last_error();
    h->context.bindTarget();
    for (const int view : {LOAMAP_VIEW_PERSPECTIVE, LOAMAP_VIEW_BIRDSEYE, LOAMAP_VIEW_PEDESTRIAN}) {
        ASSERT_EQ(loamap_set_view(r, view, 0.0, 0.0), LOAMAP_OK);
        ASSERT_EQ(loamap_set_camera_look_at(r, corner.x, corner.y,
                                            view == LOAMAP_VIEW_PEDESTRIAN ? 350.0 : 650.0,
                                            view == LOAMAP_VIEW_PEDESTRIAN ? 15.0 : 55.0, 40.0),
                  LOAMAP_OK);
        renderComplete(r);
        const loamap::Camera cam = r->map->camera();
        const glm::dvec3 at = r->map->viewProbe().toScreen(
            cam, glm::dvec3(corner, r->map->groundHeight(corner)), {W, H});
        const loamap::testing::DrawnLabel *marker = nullptr;
        const auto drawn = loamap::testing::inspect(*r->map).drawnLabels();
        for (const auto &l : drawn)
            if (l.marker == 42) marker = &l;
        ASSERT_NE(marker, nullptr) << "view " << view;
        EXPECT_NEAR(0.5 * (marker->iconPx[0] + marker->iconPx[2]), at.x, 2.0) << "view " << view;
        EXPECT_NEAR(marker->iconPx[3], at.y, 2.0) << "view " << view;
        // Drawn: the image's pixels are on the framebuffer.
        const auto rgba = h->context.readRgba();
        const int cx = int(at.x), cy = int(at.y) - 14;
        const std::size_t k = (std::size_t(cy) * W + cx) * 4; // rows top-down
        EXPECT_GT(rgba[k + 2], 180) << "view " << view;
        EXPECT_LT(rgba[k], 80) << "view " << view;
        loamap_hit hit{};
        ASSERT_EQ(loamap_pick_hit(r, cx, cy, W, H, &hit), LOAMAP_OK);
        EXPECT_EQ(hit.kind, LOAMAP_HIT_MARKER) << "view " << view;
        EXPECT_EQ(hit.id, 42u);
    }
    // Moved, then removed; bad markers are refused with the reason.
    ASSERT_EQ(loamap_update_marker(r, 42, ll.x, ll.y, pin.data(), 20, 28, 0.5, 0.5, nullptr, 0,
                                   LOAMAP_MARKER_ALWAYS_ON_TOP),
              LOAMAP_OK);
    EXPECT_EQ(loamap_update_marker(r, 43, ll.x, ll.y, pin.data(), 20, 28, 0.5, 0.5, nullptr, 0, 0),
              LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(loamap_add_marker(r, 44, ll.x, ll.y, pin.data(), 20, 28, 1.5, 0.5, nullptr, 0, 0),
              LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(loamap_last_error()).find("anchor"), std::string::npos);
    EXPECT_EQ(loamap_add_marker(r, 44, ll.x, ll.y, nullptr, 20, 28, 0.5, 0.5, nullptr, 0, 0),
              LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(loamap_add_marker(r, 44, 95.0, ll.y, pin.data(), 20, 28, 0.5, 0.5, nullptr, 0, 0),
              LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(loamap_add_marker(r, 44, ll.x, ll.y, pin.data(), 20, 28, 0.5, 0.5, nullptr, 0, 8),
              LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(loamap_remove_marker(r, 42), LOAMAP_OK);
    EXPECT_EQ(loamap_remove_marker(r, 42), LOAMAP_ERROR_INVALID_ARGUMENT);
    loamap_renderer_destroy(r);
}

TEST(CApiContentGLTest, RecordsAttributionAndRectangleQueries) {
    loamap::tools::Headless *h = loamap::test::sharedHeadless(W, H);
    ASSERT_NE(h, nullptr);
    loamap_renderer *r = loamap::test::sampleRenderer();
    ASSERT_NE(r, nullptr);
    const loamap::pack::Manifest &m = r->map->manifest();
    // The tallest named landmark: its name and OSM id.
    const loamap::pack::Landmark *tallest = nullptr;
    for (const auto &l : m.landmarks)
        if (!l.name.empty() && (!tallest || l.heightM > tallest->heightM)) tallest = &l;
    ASSERT_NE(tallest, nullptr);
    loamap_feature_record info{};
    ASSERT_EQ(loamap_feature_info(r, tallest->featureId, &info), LOAMAP_OK);
    EXPECT_STREQ(info.kind, "landmark");
    EXPECT_EQ(std::string(info.name), tallest->name);
    EXPECT_EQ(info.osm_id, tallest->osmId);
    EXPECT_GE(info.landmark_level, 0);
    EXPECT_NEAR(info.lat_deg, m.origin.latDeg, 0.05);
    EXPECT_EQ(loamap_feature_info(r, 0xFFFFFF, &info), LOAMAP_ERROR_INVALID_ARGUMENT);
    // POIs.
    ASSERT_GT(loamap_poi_count(r), 100u);
    loamap_poi_record poi{};
    ASSERT_EQ(loamap_poi_info(r, 0, &poi), LOAMAP_OK);
    EXPECT_GT(std::string(poi.name).size(), 0u);
    EXPECT_GT(std::string(poi.category).size(), 0u);
    EXPECT_EQ(loamap_poi_info(r, std::uint32_t(loamap_poi_count(r)), &poi),
              LOAMAP_ERROR_INVALID_ARGUMENT);
    // The attribution: OSM's licence first.
    EXPECT_EQ(std::string(loamap_attribution(r)).rfind("\u00A9 OpenStreetMap contributors", 0), 0u);
    EXPECT_EQ(loamap_set_attribution(r, 0), LOAMAP_OK);
    EXPECT_FALSE(r->map->options().labels.attribution);
    EXPECT_EQ(loamap_set_pois(r, 0), LOAMAP_OK);
    EXPECT_FALSE(r->map->options().labels.pois);
    // A rectangle query: the ids of the id pass inside it.
    EXPECT_EQ(loamap_query_rect(r, 0, 0, W, H, nullptr, 0), 0u); // no viewport yet
    ASSERT_EQ(loamap_resize(r, W, H, 1.0), LOAMAP_OK);
    ASSERT_EQ(loamap_set_camera_look_at(r, 0, 0, 700, 50, 0), LOAMAP_OK);
    h->context.bindTarget();
    renderComplete(r);
    const std::size_t n = loamap_query_rect(r, 200, 150, 440, 330, nullptr, 0);
    EXPECT_GE(n, 5u);
    std::vector<uint32_t> ids(n + 4, 0);
    EXPECT_EQ(loamap_query_rect(r, 200, 150, 440, 330, ids.data(), ids.size()), n);
    uint32_t picked = 0;
    ASSERT_EQ(loamap_pick(r, 320, 240, W, H, &picked), LOAMAP_OK);
    EXPECT_NE(std::find(ids.begin(), ids.begin() + long(n), picked), ids.begin() + long(n));
    loamap_hit hit{};
    ASSERT_EQ(loamap_pick_hit(r, 320, 240, W, H, &hit), LOAMAP_OK);
    EXPECT_EQ(hit.kind, LOAMAP_HIT_FEATURE);
    EXPECT_EQ(hit.id, picked);
    loamap_renderer_destroy(r);
}
