// SPDX-License-Identifier: MIT
// The world has no edge: beyond the pack's box the land or water at each stretch of its edge
// goes on (the pack's EDGE samples), fading into the clear colour, on the sample (© OpenStreetMap
// contributors, ODbL), whose box ends in the sea on the east and on land in the west.
#include "RenderHarness.h"
#include "TestPacks.h"
#include "render/GroundPass.h"

#include <loamap/MapRenderer.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace loamap;

namespace {

constexpr int W = 320, H = 240;

glm::vec3 at(const std::vector<std::uint8_t> &px, glm::dvec3 s) {
    // readRgba gives the rows top down, as screen y runs.
    const int x = int(std::lround(s.x)), y = int(std::lround(s.y));
    const std::size_t i = (std::size_t(y) * W + std::size_t(x)) * 4;
    return glm::vec3(px[i], px[i + 1], px[i + 2]) / 255.0f;
}

} // namespace

TEST(GroundGLTest, BeyondTheExtentTheEdgesLandAndWaterGoOnAndFade) {
    tools::Headless *h = test::sharedHeadless(W, H);
    ASSERT_NE(h, nullptr);
    auto made = MapRenderer::create(test::monaco(), {});
    ASSERT_TRUE(made) << made.error().message;
    MapRenderer &map = **made;
    const pack::Manifest &m = map.manifest();
    ASSERT_EQ(m.edgeWater.size(), 128u);
    // The samples: water somewhere on the east side (samples 32..63), land on the west (96..127).
    int eastWater = 0, westWater = 0;
    for (int k = 32; k < 64; ++k)
        eastWater += m.edgeWater[std::size_t(k)];
    for (int k = 96; k < 128; ++k)
        westWater += m.edgeWater[std::size_t(k)];
    EXPECT_GT(eastWater, 8);
    EXPECT_LT(westWater, 8);
    MapOptions o = map.options();
    o.labels.enabled = false;
    ASSERT_TRUE(map.setOptions(o));
    const auto &b = m.origin.boundsM;
    const double side = std::max(b[2] - b[0], b[3] - b[1]);
    const glm::dvec3 centre(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), 0.0);
    const Camera cam = Camera::lookAt(centre, 2.5 * side, 89.0, 0.0); // from straight above
    map.update(cam, 0.0);
    const auto px = test::renderRgba(*h, map, W, H);
    test::saveOutput("ground_beyond", {W, H, px});
    const glm::vec4 ground = o.style.kindColours[std::size_t(pack::FeatureKind::Ground)];
    const glm::vec4 clear = o.style.clearColor;
    auto screen = [&](double x, double y) {
        return map.viewProbe().toScreen(cam, glm::dvec3(x, y, 0.0), {W, H});
    };
    // Find an east-side sample that is water and one on the west that is land; look a little
    // beyond the box there.
    for (int k = 32; k < 64; ++k)
        if (m.edgeWater[std::size_t(k)]) {
            const double y = b[1] + (b[3] - b[1]) * (double(k - 32) + 0.5) / 32.0;
            const glm::vec3 c = at(px, screen(b[2] + 0.03 * side, y));
            EXPECT_GT(c.b - c.r, 0.15f) << "beyond the east edge, sample " << k << ": water";
            break;
        }
    for (int k = 96; k < 128; ++k)
        if (!m.edgeWater[std::size_t(k)]) {
            const double y = b[3] - (b[3] - b[1]) * (double(k - 96) + 0.5) / 32.0;
            const glm::vec3 c = at(px, screen(b[0] - 0.03 * side, y));
            EXPECT_LT(glm::length(c - glm::vec3(ground)), 0.3f * glm::length(c - glm::vec3(clear)))
                << "beyond the west edge: land, not yet faded";
            break;
        }
    // Far beyond the box (past the fade, half the extent): the clear colour, no edge.
    const glm::dvec3 far = screen(b[0] - 0.6 * side, centre.y);
    ASSERT_GT(far.x, 0.0);
    EXPECT_LT(glm::length(at(px, far) - glm::vec3(clear)), 0.02f);
    EXPECT_GT(glm::length(glm::vec3(ground) - glm::vec3(clear)), 0.05f); // the two tell apart
}

// Several packs: the edge of the box around them takes each stretch from the pack whose box
// lies there (or nearest it), at that box's nearest edge point. A west box with land all round
// beside an east box that is water on its north side only, and a gap north-west of them both.
TEST(GroundGLTest, TheJoinedEdgeTakesEachStretchFromThePackNearIt) {
    std::vector<std::uint8_t> land(64, 0), east(64, 0);
    for (int k = 32; k < 48; ++k) // the north side: the third quarter, east to west
        east[std::size_t(k)] = 1;
    const std::vector<PackEdge> packs{{{-100.0, -100.0, 0.0, 50.0}, &land},
                                      {{0.0, -100.0, 100.0, 100.0}, &east}};
    const std::vector<std::uint8_t> e = joinedEdge({-100.0, -100.0, 100.0, 100.0}, packs, 128);
    ASSERT_EQ(e.size(), 128u);
    for (int i = 0; i < 32; ++i)
        EXPECT_EQ(e[std::size_t(i)], 0) << "south " << i;
    for (int i = 32; i < 64; ++i)
        EXPECT_EQ(e[std::size_t(i)], 0) << "east " << i;
    // The north side runs east to west: the east box's water, then over the gap the nearest
    // box's edge there (the east box's west side, then the west box's north side): land.
    for (int i = 64; i < 80; ++i)
        EXPECT_EQ(e[std::size_t(i)], 1) << "north, east box " << i;
    for (int i = 80; i < 96; ++i)
        EXPECT_EQ(e[std::size_t(i)], 0) << "north, the gap " << i;
    for (int i = 96; i < 128; ++i)
        EXPECT_EQ(e[std::size_t(i)], 0) << "west " << i;
    // Without samples a pack is land all round; without packs the edge is land.
    const std::vector<std::uint8_t> none;
    EXPECT_EQ(joinedEdge({0.0, 0.0, 1.0, 1.0}, {{{0.0, 0.0, 1.0, 1.0}, &none}}, 8),
              std::vector<std::uint8_t>(8, 0));
    EXPECT_EQ(joinedEdge({0.0, 0.0, 1.0, 1.0}, {}, 4), std::vector<std::uint8_t>(4, 0));
}
