// SPDX-License-Identifier: MIT
// The user's position on the map: the puck is drawn at the position's screen point in its
// colour, grey once the fix is stale, and nothing is drawn without a fix.
#include "RenderHarness.h"
#include "TestPacks.h"

#include <loamap/MapRenderer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace loamap;

namespace {

constexpr int W = 240, H = 180;

struct Rgb {
    int r, g, b;
};
Rgb at(const std::vector<std::uint8_t> &px, glm::dvec2 p) {
    // readRgba gives the rows top down, as screen y runs.
    const int x = int(std::lround(p.x)), y = int(std::lround(p.y));
    const std::size_t i = (std::size_t(y) * W + std::size_t(x)) * 4;
    return {px[i], px[i + 1], px[i + 2]};
}

// The sample pack on a renderer with the default options (null after a reported failure).
std::unique_ptr<MapRenderer> sampleMap() {
    auto made = MapRenderer::create(test::monaco(), {});
    if (!made) {
        ADD_FAILURE() << made.error().message;
        return nullptr;
    }
    return std::move(*made);
}

} // namespace

TEST(PuckGLTest, ThePositionIsDrawnWhereItIsAndGreyWhenStale) {
    tools::Headless *h = test::sharedHeadless(W, H);
    ASSERT_NE(h, nullptr);
    const auto made = sampleMap();
    ASSERT_TRUE(made);
    // The puck alone: a street's name placed, faded or moved between the frames compared would
    // change the pixels under it too.
    MapOptions noLabels = made->options();
    noLabels.labels.enabled = false;
    ASSERT_TRUE(made->setOptions(noLabels));
    MapRenderer &map = *made;
    const pack::Origin &o = map.manifest().origin;
    const Camera cam = Camera::lookAt(glm::dvec3(0.0), 250.0, 60.0, 0.0);
    map.update(cam, 100.0);
    const auto before = test::renderRgba(*h, map, W, H);
    Location fix;
    fix.latDeg = o.latDeg, fix.lonDeg = o.lonDeg; // the pack's origin: local (0, 0)
    fix.headingDeg = 90.0, fix.accuracyM = 0.0, fix.timeS = 100.0;
    ASSERT_TRUE(map.setLocation(fix));
    const ShownLocation shown = map.location();
    ASSERT_TRUE(shown.valid);
    EXPECT_LT(glm::length(shown.positionM), 0.01);
    const auto after = test::renderRgba(*h, map, W, H);
    const glm::dvec3 s = map.viewProbe().toScreen(
        cam, glm::dvec3(shown.positionM, map.groundHeight(shown.positionM)), {W, H});
    ASSERT_GT(s.x, 10.0);
    ASSERT_LT(s.x, W - 10.0);
    ASSERT_GT(s.y, 10.0);
    ASSERT_LT(s.y, H - 10.0);
    // At the arrow's centre the puck's blue; a few pixels off it the city unchanged.
    const Rgb c = at(after, glm::dvec2(s));
    EXPECT_GT(c.b - c.r, 80) << c.r << " " << c.g << " " << c.b;
    const Rgb b0 = at(before, glm::dvec2(s));
    EXPECT_GT(std::abs(c.b - b0.b) + std::abs(c.r - b0.r), 60) << "the puck changed the pixel";
    const Rgb far = at(after, glm::dvec2(s) + glm::dvec2(40.0, 0.0));
    const Rgb far0 = at(before, glm::dvec2(s) + glm::dvec2(40.0, 0.0));
    EXPECT_LE(std::abs(far.r - far0.r) + std::abs(far.g - far0.g) + std::abs(far.b - far0.b), 6);
    test::saveOutput("puck", {W, H, after});
    EXPECT_EQ(map.pick(int(s.x), int(s.y), W, H), kPickLocation);
    EXPECT_NE(map.pick(int(s.x) + 40, int(s.y), W, H), kPickLocation);
    // A fix older than kLocationStaleS: grey.
    map.update(cam, 100.0 + kLocationStaleS + 1.0);
    EXPECT_TRUE(map.location().stale);
    const auto stale = test::renderRgba(*h, map, W, H);
    const Rgb g = at(stale, glm::dvec2(s));
    EXPECT_LT(std::abs(g.b - g.r), 40) << g.r << " " << g.g << " " << g.b;
    EXPECT_GT(std::abs(g.b - c.b) + std::abs(g.r - c.r), 60);
    // No fix: nothing drawn.
    map.clearLocation();
    const auto cleared = test::renderRgba(*h, map, W, H);
    const Rgb n = at(cleared, glm::dvec2(s));
    EXPECT_LE(std::abs(n.r - b0.r) + std::abs(n.g - b0.g) + std::abs(n.b - b0.b), 6);
}

TEST(PuckGLTest, TheTravelledPartOfTheRouteIsDimmed) {
    tools::Headless *h = test::sharedHeadless(W, H);
    ASSERT_NE(h, nullptr);
    const auto pack = test::monaco();
    MapOptions o;
    o.route.corridor = false;
    o.labels.enabled = false;
    auto made = MapRenderer::create(pack, o);
    ASSERT_TRUE(made) << made.error().message;
    MapRenderer &map = **made;
    const Camera cam = Camera::lookAt(glm::dvec3(0.0), 500.0, 89.0, 0.0);
    map.update(cam, 10.0);
    ASSERT_TRUE(map.setRoute({{-200.0, 0.0}, {200.0, 0.0}}));
    const auto whole = test::renderRgba(*h, map, W, H);
    const pack::Origin &po = pack->manifest().origin;
    Location fix;
    fix.latDeg = po.latDeg, fix.lonDeg = po.lonDeg, fix.timeS = 10.0; // local (0, 0): halfway
    ASSERT_TRUE(map.setLocation(fix));
    EXPECT_NEAR(map.routeProgress().travelledM, 200.0, 1.0);
    const auto half = test::renderRgba(*h, map, W, H);
    test::saveOutput("route-travelled", {W, H, half});
    const auto screen = [&](double x) {
        return glm::dvec2(
            map.viewProbe().toScreen(cam, {x, 0.0, map.groundHeight({x, 0.0})}, {W, H}));
    };
    const Rgb behindBefore = at(whole, screen(-120.0)), behindAfter = at(half, screen(-120.0));
    const Rgb aheadBefore = at(whole, screen(120.0)), aheadAfter = at(half, screen(120.0));
    EXPECT_LE(std::abs(aheadAfter.b - aheadBefore.b) + std::abs(aheadAfter.r - aheadBefore.r), 6)
        << "ahead: the route as it was";
    EXPECT_GT(std::abs(behindAfter.b - behindBefore.b) + std::abs(behindAfter.r - behindBefore.r),
              40)
        << "behind: dimmed";
    EXPECT_LT(behindAfter.b - behindAfter.r, behindBefore.b - behindBefore.r) << "greyer";
}

TEST(PuckGLTest, APositionOutsideThePackIsShownAtItsEdgePointingThere) {
    tools::Headless *h = test::sharedHeadless(W, H);
    ASSERT_NE(h, nullptr);
    const auto made = sampleMap();
    ASSERT_TRUE(made);
    MapRenderer &map = *made;
    const pack::Origin &o = map.manifest().origin;
    const glm::dvec2 edge(0.0, o.boundsM[3]);
    const Camera cam = Camera::lookAt(glm::dvec3(edge, 0.0), 400.0, 89.0, 0.0);
    map.update(cam, 10.0);
    const glm::dvec2 far = edge + glm::dvec2(0.0, 5000.0); // 5 km north of the pack
    const glm::dvec2 ll = test::latLonOf(o, far);
    Location fix;
    fix.latDeg = ll.x, fix.lonDeg = ll.y, fix.timeS = 10.0;
    ASSERT_TRUE(map.setLocation(fix)) << "accepted, never an error";
    EXPECT_GT(map.location().positionM.y, o.boundsM[3] + 4000.0) << "the true position is kept";
    const auto px = test::renderRgba(*h, map, W, H);
    const glm::dvec3 s = map.viewProbe().toScreen(cam, {edge, map.groundHeight(edge)}, {W, H});
    const Rgb c = at(px, glm::dvec2(s));
    EXPECT_GT(c.b - c.r, 80) << "drawn at the edge";
    EXPECT_EQ(map.pick(int(s.x), int(s.y), W, H), kPickLocation);
}
