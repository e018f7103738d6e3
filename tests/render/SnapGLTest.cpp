// SPDX-License-Identifier: MIT
// The snap at rest on the real sample pack (Monaco, © OpenStreetMap contributors): with the
// app's clock, a still camera in a blend zone shows the cross-fade, then eases to exactly the
// snapped picture, with no frame jumping; without the app's clock nothing animates.
#include "RenderHarness.h"
#include "TestPacks.h"

#include <loamap/MapRenderer.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <cstdlib>

using namespace loamap;
using loamap::testing::inspect;

class SnapGLTest : public test::GlTest {};

namespace {

// Mean absolute difference per channel.
double meanDiff(const std::vector<std::uint8_t> &a, const std::vector<std::uint8_t> &b) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        sum += std::abs(int(a[i]) - int(b[i]));
    return sum / double(a.size());
}

} // namespace

TEST_F(SnapGLTest, StillCameraEasesToTheDominantLoa) {
    constexpr int W = 240, H = 180;
    tools::Headless *h = target(W, H);
    const Camera cam = Camera::lookAt(glm::dvec3(0.0), 700.0, 45.0, 20.0); // LOA0/1 blend
    auto frame = [&](MapRenderer &map) {
        h->context.bindTarget();
        map.render(W, H);
        return h->context.readRgba();
    };
    // References: the cross-fade and the snapped picture, without the app's clock.
    MapOptions o;
    o.landmarks.enabled = false; // their displacement moves per frame
    auto fade = MapRenderer::create(test::monaco(), o);
    ASSERT_TRUE(fade);
    (*fade)->setCamera(cam);
    h->context.bindTarget();
    ASSERT_TRUE(inspect(**fade).renderComplete(W, H).complete);
    const auto crossFade = frame(**fade);
    EXPECT_EQ(frame(**fade), crossFade) << "without update() nothing animates";
    MapOptions so = o;
    so.loa.snap = true;
    ASSERT_TRUE((*fade)->setOptions(so));
    const auto snapped = frame(**fade);
    ASSERT_GT(meanDiff(crossFade, snapped), 0.5) << "the view is not in a blend zone";

    // The app's clock: 30 frames a second, camera still from t = 0.
    ASSERT_TRUE((*fade)->setOptions(o));
    double t = 0.0;
    (*fade)->update(cam, t);
    const auto first = frame(**fade);
    EXPECT_EQ(first, crossFade);
    auto previous = first;
    double biggestStep = 0.0;
    for (int i = 1; i <= 30; ++i) {
        t = i / 30.0;
        (*fade)->update(cam, t);
        const auto now = frame(**fade);
        if (t < 0.3 - 1e-9) {
            EXPECT_EQ(now, crossFade) << "snapping before the rest time";
        }
        biggestStep = std::max(biggestStep, meanDiff(previous, now));
        previous = now;
    }
    EXPECT_EQ(previous, snapped) << "not the snapped picture after 0.3 + 0.5 s";
    EXPECT_LT(biggestStep, 0.5 * meanDiff(crossFade, snapped)) << "the snap jumps";
}
