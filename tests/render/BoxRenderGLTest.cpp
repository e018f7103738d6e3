// SPDX-License-Identifier: MIT
// First render test: a lit extruded box on a ground plane (golden + analytic).
#include "RenderHarness.h"

#include <loamap/testing/TestScenes.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace loamap;

class BoxRenderGLTest : public test::GlTest {};

namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;

// The box is reddish (200,120,90); ground and sky are not, under any light in the scene.
bool isBoxPixel(const std::uint8_t *p) { return int(p[0]) - int(p[1]) > 30; }

} // namespace

TEST_F(BoxRenderGLTest, MatchesGoldenAndProjectedTopEdge) {
    tools::Headless *h = target(kWidth, kHeight);
    h->renderer->addMesh(scenes::boxOnGround());
    // Heading 0 looks north, so the box's far top edge is parallel to the image rows.
    const Camera camera = Camera::lookAt(glm::dvec3(0.0), 120.0, 30.0, 0.0);
    tools::Image img = h->renderFrame(camera);
    EXPECT_EQ(h->renderer->stats().drawCalls, 1u);
    EXPECT_EQ(h->renderer->stats().triangles, 14u); // ground 2 + box 12

    // Analytic: the top of the box in the centre column is the far top edge (y = +half,
    // z = height). A pixel is covered when its centre is below the edge, so the first box row
    // is the one whose centre passes the projected edge.
    const glm::dvec3 edge = camera.projectToPixel(
        glm::dvec3(0.0, scenes::kBoxHalfM, scenes::kBoxHeightM), kWidth, kHeight);
    const int predictedRow = static_cast<int>(std::ceil(edge.y - 0.5));
    int topRow = -1;
    for (int y = 0; y < kHeight && topRow < 0; ++y)
        if (isBoxPixel(img.pixel(kWidth / 2, y))) topRow = y;
    ASSERT_GE(topRow, 0) << "no box pixel in the centre column";
    EXPECT_NEAR(topRow, predictedRow, 1) << "projected edge at y=" << edge.y;

    // Bottom: the near bottom edge (y = -half, z = 0) bounds the box from below.
    const glm::dvec3 bottom =
        camera.projectToPixel(glm::dvec3(0.0, -scenes::kBoxHalfM, 0.0), kWidth, kHeight);
    int bottomRow = -1;
    for (int y = kHeight - 1; y >= 0 && bottomRow < 0; --y)
        if (isBoxPixel(img.pixel(kWidth / 2, y))) bottomRow = y;
    EXPECT_NEAR(bottomRow, static_cast<int>(std::ceil(bottom.y - 0.5)) - 1, 1);

    // Golden: llvmpipe is deterministic for one Mesa build; the tolerance absorbs rounding
    // differences between CPU SIMD paths (seen: +-2 on shaded faces) and a few edge pixels
    // whose coverage flips.
    EXPECT_TRUE(
        test::matchesGolden("box_on_ground", img, {.perChannel = 3, .maxDifferingPixels = 40}));
}

TEST_F(BoxRenderGLTest, GoldenComparisonCatchesAChange) {
    // The harness must fail when the picture changes: move the box and compare to the same
    // golden. (Skipped while regenerating goldens.)
    if (const char *u = std::getenv("UPDATE_GOLDEN"); u && std::string(u) == "1") GTEST_SKIP();
    tools::Headless *h = target(kWidth, kHeight);
    h->renderer->addMesh(scenes::boxOnGround(), glm::dvec3(15.0, 0.0, 0.0));
    tools::Image img = h->renderFrame(Camera::lookAt(glm::dvec3(0.0), 120.0, 30.0, 0.0));
    EXPECT_FALSE(
        test::matchesGolden("box_on_ground", img, {.perChannel = 3, .maxDifferingPixels = 40}));
}
