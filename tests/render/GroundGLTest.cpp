// SPDX-License-Identifier: MIT
// The map stands on ground: no clear colour shows through gaps between blocks or
// the squeeze zones around landmarks, and the sea from the coastline is water.
#include "RenderHarness.h"
#include "TestPacks.h"

#include <loamap/MapRenderer.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace loamap;
using loamap::testing::inspect;

class GroundGLTest : public test::GlTest {};

namespace {

glm::u8vec3 rgb8(const glm::vec4 &c) { return glm::u8vec3(glm::round(glm::vec3(c) * 255.0f)); }

// Pixels within 2 levels per channel of `c`.
int countColour(const std::vector<std::uint8_t> &rgba, glm::u8vec3 c) {
    int n = 0;
    for (std::size_t i = 0; i + 3 < rgba.size(); i += 4)
        n += std::abs(rgba[i] - c.r) <= 2 && std::abs(rgba[i + 1] - c.g) <= 2 &&
             std::abs(rgba[i + 2] - c.b) <= 2;
    return n;
}

const pack::Feature *featureById(const pack::Manifest &m, std::uint32_t id) {
    for (const pack::Feature &f : m.features)
        if (f.id == id) return &f;
    return nullptr;
}

} // namespace

TEST_F(GroundGLTest, TheCityStandsOnGroundNotOnTheClearColour) {
    constexpr int W = 320, H = 240;
    tools::Headless *h = target(W, H);
    for (const bool ground : {true, false}) {
        MapOptions o;
        o.style.ground = ground;
        o.labels.attribution = false; // its anti-aliased edges may match the clear colour
        auto map = MapRenderer::create(test::monaco(), o);
        ASSERT_TRUE(map);
        // From above the old town: blocks with gaps, roads, landmarks with squeeze zones.
        (*map)->setCamera(Camera::lookAt(glm::dvec3(0.0), 600.0, 90.0, 0.0));
        h->context.bindTarget();
        ASSERT_TRUE(inspect(**map).renderComplete(W, H).complete);
        const auto rgba = h->context.readRgba();
        const int clear = countColour(rgba, rgb8(o.style.clearColor));
        const int paper = countColour(rgba, rgb8(o.style.kindColours[8]));
        if (ground) {
            EXPECT_EQ(clear, 0) << "the clear colour shows inside the pack's extent";
            EXPECT_GT(paper, W * H / 100) << "the ground shows between the blocks";
        } else {
            EXPECT_GT(clear, W * H / 100); // the control: without ground the gaps are clear
        }
    }
}

TEST_F(GroundGLTest, TheOpenSeaBeyondTheCoastIsWater) {
    constexpr int W = 160, H = 120;
    target(W, H);
    auto map = MapRenderer::create(test::monaco());
    ASSERT_TRUE(map);
    const auto &m = (*map)->manifest();
    const auto &b = m.origin.boundsM;
    // South-east corner of the extent: open sea, 1 km off the harbour; north-west: France.
    (*map)->setCamera(
        Camera::lookAt(glm::dvec3(b[2] - 150.0, b[1] + 150.0, 0.0), 200.0, 90.0, 0.0));
    const pack::Feature *sea = featureById(m, (*map)->pick(W / 2, H / 2, W, H));
    ASSERT_NE(sea, nullptr) << "nothing drawn at sea";
    EXPECT_EQ(sea->kind, pack::FeatureKind::Water);
    (*map)->setCamera(
        Camera::lookAt(glm::dvec3(b[0] + 150.0, b[3] - 150.0, 0.0), 200.0, 90.0, 0.0));
    const pack::Feature *land = featureById(m, (*map)->pick(W / 2, H / 2, W, H));
    EXPECT_TRUE(land == nullptr || land->kind != pack::FeatureKind::Water);
}
