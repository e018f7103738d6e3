// SPDX-License-Identifier: MIT
// Per-feature draw ranges (scene/FeatureRanges.h) change the work, never the picture: the real
// sample pack (Monaco, © OpenStreetMap contributors) rendered with them and with whole tiles
// (the vertex stage culling every feature of the other pass) gives the same pixels in blend
// zones, snapped, in the vertical transition, with landmarks and in the bird's-eye view. The
// same pixels within the last bit: a whole tile a landmark's zone may clip is drawn by the
// colour program that cuts per pixel, its ranges only for those blocks (the rest by the plain
// one), and the two programs may round a colour's last bit apart.
#include "RenderHarness.h"
#include "TestPacks.h"

#include <loamap/MapRenderer.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <string>

using namespace loamap;
using loamap::testing::inspect;

class FeatureRangesGLTest : public test::GlTest {};

TEST_F(FeatureRangesGLTest, RangesDrawTheSamePixelsAsWholeTiles) {
    constexpr int W = 320, H = 240;
    tools::Headless *h = target(W, H);
    struct Case {
        std::string name;
        Camera camera;
        std::function<void(MapOptions &)> set;
    };
    const std::vector<Case> cases = {
        {"LOA0/1 blend", Camera::lookAt(glm::dvec3(0.0), 700.0, 45.0, 20.0), {}},
        {"LOA1/2 blend", Camera::lookAt(glm::dvec3(0.0), 1300.0, 40.0, 0.0), {}},
        {"snapped", Camera::lookAt(glm::dvec3(0.0), 700.0, 45.0, 20.0),
         [](MapOptions &o) { o.loa.snap = true; }},
        {"vertical", Camera::lookAt(glm::dvec3(0.0), 700.0, 45.0, 20.0),
         [](MapOptions &o) { o.loa.transition = TransitionMode::Vertical; }},
        {"landmarks off", Camera::lookAt(glm::dvec3(100.0, 0.0, 0.0), 500.0, 30.0, 90.0),
         [](MapOptions &o) { o.landmarks.enabled = false; }},
        {"bird's-eye", Camera::lookAt(glm::dvec3(0.0), 900.0, 35.0, 200.0),
         [](MapOptions &o) { o.view.mode = ViewMode::BirdsEye; }},
    };
    auto map = MapRenderer::create(test::monaco());
    ASSERT_TRUE(map);
    for (const Case &c : cases) {
        SCOPED_TRACE(c.name);
        MapOptions o;
        o.landmarks.cages = false; // caged landmarks settle slower (LandmarkCageGLTest)
        // Far versions are chosen feature by feature through the ranges, a whole tile's at its
        // nearest point: the same versions both ways only without them (FarVersionsGLTest).
        o.loa.farVersions = false;
        if (c.set) c.set(o);
        auto renderWith = [&](bool ranges, FrameStats *stats) {
            o.loa.featureRanges = ranges;
            EXPECT_TRUE((*map)->setOptions(o));
            h->context.bindTarget();
            const FrameStats st = (*map)->render(W, H);
            if (stats) *stats = st;
            return h->context.readRgba();
        };
        ASSERT_TRUE((*map)->setOptions(o));
        (*map)->update(c.camera, 0.0); // a fixed clock: no animation moves between the frames
        h->context.bindTarget();
        EXPECT_TRUE(inspect(**map).renderComplete(W, H).complete);
        for (int i = 0; i < 40; ++i) // landmark offsets settle (they move a step per frame)
            (*map)->render(W, H);
        FrameStats ranged, whole;
        const auto a = renderWith(true, &ranged);
        const auto b = renderWith(false, &whole);
        const auto again = renderWith(true, nullptr);
        ASSERT_EQ(a, again) << "frames of one view differ: the comparison would mean nothing";
        int differing = 0;
        for (std::size_t i = 0; i < a.size(); i += 4)
            for (std::size_t k = 0; k < 3; ++k)
                if (std::abs(int(a[i + k]) - int(b[i + k])) > 1) {
                    ++differing;
                    break;
                }
        EXPECT_EQ(differing, 0);
        EXPECT_LT(ranged.triangles, whole.triangles) << "the ranges skip nothing";
        if (differing) {
            test::saveOutput("feature_ranges_" + std::to_string(&c - cases.data()) + "_ranged",
                             {W, H, a});
            test::saveOutput("feature_ranges_" + std::to_string(&c - cases.data()) + "_whole",
                             {W, H, b});
        }
    }
}
