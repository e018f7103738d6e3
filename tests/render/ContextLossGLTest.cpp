// SPDX-License-Identifier: MIT
// An app's life: the GL context taken away and given back (a real new EGL context: every name
// of the old one is gone), memory trimmed. The settled frame after each is byte-identical to
// the one before; what the app changed while the context was away shows once it is back. Real
// data: the sample (© OpenStreetMap contributors, ODbL) and Montserrat's SRTM tile (public
// domain).
#include "RenderHarness.h"
#include "TestPacks.h"

#include <loamap/MapRenderer.h>
#include <loamap/Route.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

using namespace loamap;

namespace {

constexpr int W = 320, H = 240;

class ContextLossGLTest : public test::GlTest {};

// Frames until one is settled (every tile drawn, nothing moving), then its pixels.
std::vector<std::uint8_t> settled(tools::Headless &h, MapRenderer &map) {
    for (int i = 0; i < 3000; ++i) {
        h.context.bindTarget();
        const FrameStats st = map.render(W, H);
        if (st.settled) return h.context.readRgba();
        if (!st.complete) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ADD_FAILURE() << "no settled frame in 3000";
    return {};
}

int differing(const std::vector<std::uint8_t> &a, const std::vector<std::uint8_t> &b) {
    if (a.size() != b.size()) return -1;
    int n = 0;
    for (std::size_t i = 0; i < a.size(); i += 4)
        n += a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2];
    return n;
}

// A car route of 500 m or more between deterministic road nodes.
std::vector<glm::dvec2> someRoute(const pack::RoadNetwork &n) {
    std::vector<glm::dvec2> nodes;
    for (const pack::NetworkRoad &r : n.roads)
        if (r.roadClass >= 1)
            for (std::uint32_t k : r.nodes)
                nodes.emplace_back(n.nodesM[k][0], n.nodesM[k][1]);
    for (std::size_t i = 0; i < 50 && !nodes.empty(); ++i) {
        const glm::dvec2 a = nodes[(i * 7919) % nodes.size()],
                         b = nodes[(i * 104729 + 17) % nodes.size()];
        if (glm::distance(a, b) < 500.0) continue;
        if (auto r = shortestRoute(n, a, b)) return r->pointsM;
    }
    return {};
}

Marker pin(std::uint32_t id, glm::dvec2 at) {
    Marker m;
    m.id = id, m.positionM = at, m.width = 16, m.height = 20, m.text = "Here";
    for (int i = 0; i < m.width * m.height; ++i)
        m.rgba.insert(m.rgba.end(), {200, 30, 30, 255});
    return m;
}

} // namespace

TEST_F(ContextLossGLTest, TheSettledFrameAfterARestoreIsTheOneBefore) {
    tools::Headless *h = target(W, H);
    const auto &pack = test::monaco();
    MapOptions o;
    o.style.depthCues = DepthCues::Shadows; // the sun's map, made again
    auto made = MapRenderer::create(pack, o);
    ASSERT_TRUE(made);
    MapRenderer &map = **made;
    const std::vector<glm::dvec2> route = someRoute(pack->manifest().roads);
    ASSERT_GE(route.size(), 2u);
    const glm::dvec2 mid = route[route.size() / 2];
    map.setCamera(Camera::lookAt(glm::dvec3(mid, 0.0), 900.0, 50.0, 30.0));
    const std::vector<std::uint8_t> plain = settled(*h, map);
    ASSERT_TRUE(map.setRoute(route));
    ASSERT_TRUE(map.setMarker(pin(3, mid)));
    GeneralizationLens lens;
    lens.centreM = route.front(), lens.radiusM = 150.0, lens.loa = 0;
    const auto lensId = map.addLens(lens);
    ASSERT_TRUE(lensId);
    const std::vector<std::uint8_t> before = settled(*h, map);
    ASSERT_FALSE(before.empty());
    EXPECT_GT(differing(plain, before), 200) << "the route, marker and lens show";
    const std::uint32_t pickedBefore = map.pick(W / 2, H / 2, W, H);

    map.contextLost();
    ASSERT_TRUE(h->replaceContext()); // a new context: none of the old names exist in it
    EXPECT_TRUE(map.isContextLost());
    h->context.bindTarget();
    const FrameStats lost = map.render(W, H);
    EXPECT_FALSE(lost.complete);
    EXPECT_EQ(lost.drawCalls, 0u);
    EXPECT_FALSE(map.needsFrame());
    EXPECT_EQ(map.pick(W / 2, H / 2, W, H), 0u);
    ASSERT_TRUE(map.contextRestored());
    EXPECT_FALSE(map.isContextLost());
    EXPECT_TRUE(map.needsFrame());
    const std::vector<std::uint8_t> after = settled(*h, map);
    EXPECT_EQ(differing(before, after), 0);
    EXPECT_EQ(map.pick(W / 2, H / 2, W, H), pickedBefore);

    // Changes made while the context is away show once it is back: without the route, the
    // marker and the lens the map is the plain one again.
    map.contextLost();
    ASSERT_TRUE(h->replaceContext());
    map.clearRoute();
    EXPECT_TRUE(map.removeMarker(3));
    EXPECT_TRUE(map.removeLens(*lensId));
    ASSERT_EQ(map.lensCount(), 0u);
    ASSERT_TRUE(map.contextRestored());
    EXPECT_EQ(differing(plain, settled(*h, map)), 0);
    test::saveOutput("context_restored", {W, H, after});
}

TEST_F(ContextLossGLTest, SteppedTerrainWithItsDrapeAndShadowsComesBackTheSame) {
    tools::Headless *h = target(W, H);
    std::vector<prep::Building> town;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
            town.push_back(test::rectBuilding(1000 + i * 6 + j, -120.0 + i * 40.0,
                                              -120.0 + j * 40.0, -100.0 + i * 40.0,
                                              -100.0 + j * 40.0, 12.0 + 3.0 * ((i + j) % 4)));
    const auto pack = test::montserratWith(std::move(town), "context-loss");
    ASSERT_TRUE(pack);
    MapOptions o;
    o.terrain.mode = TerrainMode::Stepped;
    o.style.depthCues = DepthCues::Shadows;
    auto made = MapRenderer::create(pack, o);
    ASSERT_TRUE(made);
    MapRenderer &map = **made;
    map.setCamera(Camera::lookAt(glm::dvec3(0.0, 0.0, 600.0), 1500.0, 45.0, 20.0));
    const std::vector<std::uint8_t> before = settled(*h, map);
    ASSERT_FALSE(before.empty());
    map.contextLost();
    ASSERT_TRUE(h->replaceContext());
    ASSERT_TRUE(map.contextRestored());
    const std::vector<std::uint8_t> after = settled(*h, map);
    EXPECT_EQ(differing(before, after), 0);
    test::saveOutput("context_restored_stepped", {W, H, after});
}

TEST_F(ContextLossGLTest, TrimmedCachesRefillToTheSameFrame) {
    tools::Headless *h = target(W, H);
    auto made = MapRenderer::create(test::monaco());
    ASSERT_TRUE(made);
    MapRenderer &map = **made;
    const auto &b = map.manifest().origin.boundsM;
    map.setCamera(Camera::lookAt(glm::dvec3(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), 0.0), 1200.0,
                                 45.0, 0.0));
    const std::vector<std::uint8_t> before = settled(*h, map);
    ASSERT_FALSE(before.empty());
    h->context.bindTarget();
    const FrameStats full = map.render(W, H);
    ASSERT_GT(full.gpuBytes, 0u);
    for (const double keep : {0.5, 0.0}) {
        map.trimMemory(keep);
        EXPECT_TRUE(map.needsFrame());
        h->context.bindTarget();
        MapOptions few = map.options(); // one upload: the frame shows what the trim kept
        const MapOptions was = few;
        few.streaming.maxUploadsPerFrame = 1;
        ASSERT_TRUE(map.setOptions(few));
        const FrameStats next = map.render(W, H);
        EXPECT_LT(next.gpuBytes, full.gpuBytes) << "keep " << keep;
        if (keep == 0.0) {
            EXPECT_LE(next.tilesResident, 1u); // the one upload
        }
        EXPECT_FALSE(next.complete) << "keep " << keep;
        ASSERT_TRUE(map.setOptions(was));
        EXPECT_EQ(differing(before, settled(*h, map)), 0) << "keep " << keep;
    }
}
