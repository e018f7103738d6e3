// SPDX-License-Identifier: MIT
#include "gl/Interface.h"
#include "landmarks/DeformationTexture.h"
#include "scene/FeatureTable.h"

#include <loamap/Landmarks.h>

#include <gtest/gtest.h>

using namespace loamap;

namespace {
constexpr float kStart = 1000.0f, kEnd = 5000.0f, kEps = 0.1f * (kEnd - kStart);
}

TEST(LandmarksTest, ScaleIsContinuousAcrossEveryBoundary) {
    for (float b : {kStart - kEps, kStart + kEps, kEnd - kEps, kEnd + kEps}) {
        const float below = landmarkScale(b - 1e-3f, kStart, kEnd, kEps);
        const float above = landmarkScale(b + 1e-3f, kStart, kEnd, kEps);
        EXPECT_LT(std::abs(above - below), 1e-4f) << "at " << b;
    }
    // And nowhere a jump: dense sweep over the whole range.
    float previous = landmarkScale(0.0f, kStart, kEnd, kEps);
    for (float d = 0.5f; d < 7000.0f; d += 0.5f) {
        const float s = landmarkScale(d, kStart, kEnd, kEps);
        // Steepest part: the end blend, 1.5 (dEnd/dStart - 1) / (2 eps) per metre, times 0.5 m.
        EXPECT_LT(std::abs(s - previous),
                  0.5f * 1.5f * (kEnd / kStart - 1.0f) / (2.0f * kEps) + 1e-5f)
            << d;
        previous = s;
    }
}

TEST(LandmarksTest, ScaleIsDOverDStartInsideAndOneOutside) {
    for (float d : {kStart + kEps, 2000.0f, 3333.0f, kEnd - kEps - 1.0f})
        EXPECT_FLOAT_EQ(landmarkScale(d, kStart, kEnd, kEps), d / kStart);
    for (float d : {0.0f, 100.0f, kStart - kEps - 1.0f, kEnd + kEps + 1.0f, 1e6f})
        EXPECT_EQ(landmarkScale(d, kStart, kEnd, kEps), 1.0f);
}

TEST(LandmarksTest, ScaleIsMonotoneWhereExpected) {
    float previous = 0.0f;
    for (float d = kStart - kEps; d < kEnd - kEps; d += 1.0f) {
        const float s = landmarkScale(d, kStart, kEnd, kEps);
        EXPECT_GE(s, previous - 1e-6f) << d;
        previous = s;
    }
    // In the end blend, d/d_start still grows while its weight falls, so s peaks early in
    // [d_end - eps, d_end + eps]; from d_end on it falls monotonically back to 1.
    previous = landmarkScale(kEnd, kStart, kEnd, kEps);
    for (float d = kEnd; d < kEnd + kEps; d += 1.0f) {
        const float s = landmarkScale(d, kStart, kEnd, kEps);
        EXPECT_LE(s, previous + 1e-6f) << d;
        previous = s;
    }
    EXPECT_NEAR(previous, 1.0f, 1e-3f);
}

TEST(LandmarksTest, BreathingStillGrowsWhenApproached) {
    // With breathing the projected size s*h/d rises as d falls, instead of staying constant.
    const float near = landmarkScale(2000.0f, kStart, kEnd, kEps, 0.2f) / 2000.0f;
    const float far = landmarkScale(4000.0f, kStart, kEnd, kEps, 0.2f) / 4000.0f;
    EXPECT_GT(near, far * 1.1f);
    EXPECT_GT(landmarkScale(3000.0f, kStart, kEnd, kEps, 0.2f), 1.0f);
}

TEST(LandmarksTest, DisplacementSeparatesOverlappingAndLeavesDistantAlone) {
    std::vector<LandmarkState> lms(3);
    lms[0] = {1, {0.0f, 0.0f}, 10.0f, 3.0f, {0.0f, 0.0f}};    // big
    lms[1] = {2, {30.0f, 0.0f}, 10.0f, 1.5f, {0.0f, 0.0f}};   // overlaps: needs 2*(30+15) = 90 m
    lms[2] = {3, {5000.0f, 0.0f}, 10.0f, 2.0f, {0.0f, 0.0f}}; // far away
    DisplacementSettings s;
    s.maxIterations = 200;
    resolveDisplacement(lms, s);
    const float dist =
        glm::length((lms[1].centreEnu + lms[1].offsetM) - (lms[0].centreEnu + lms[0].offsetM));
    EXPECT_GE(dist, 90.0f - 0.5f);
    // Along the line between them, the larger-scaled one moving less (weights 1.5/4.5, 3/4.5).
    EXPECT_LT(lms[0].offsetM.x, 0.0f);
    EXPECT_GT(lms[1].offsetM.x, 0.0f);
    EXPECT_NEAR(std::abs(lms[0].offsetM.y) + std::abs(lms[1].offsetM.y), 0.0f, 1e-4f);
    EXPECT_NEAR(-lms[0].offsetM.x / lms[1].offsetM.x, 1.5f / 3.0f, 1e-3f);
    EXPECT_EQ(lms[2].offsetM, glm::vec2(0.0f));
}

TEST(LandmarksTest, DisplacementChangeIsRateLimited) {
    std::vector<LandmarkState> lms = {{1, {0, 0}, 10, 2, {0, 0}}, {2, {1, 0}, 10, 2, {0, 0}}};
    DisplacementSettings s;
    s.maxStepM = 2.0f;
    resolveDisplacement(lms, s);
    for (const auto &l : lms)
        EXPECT_LE(glm::length(l.offsetM), 2.0f + 1e-4f);
    // Coincident centres still separate (a fixed direction instead of NaN).
    for (const auto &l : lms)
        EXPECT_TRUE(std::isfinite(l.offsetM.x));
}

TEST(LandmarksTest, SqueezeMapsTheZoneOntoItselfContinuously) {
    const float r = 10.0f, s = 2.0f, zeta = 2.0f; // zone = 40 m
    EXPECT_FALSE(landmarkSqueeze({41.0f, 0.0f}, r, s, zeta).inside);
    const Squeeze edge = landmarkSqueeze({39.999f, 0.0f}, r, s, zeta);
    EXPECT_NEAR(edge.translationM.x, 0.0f, 1e-2f); // identity at the zone's rim
    EXPECT_NEAR(edge.scale, 1.0f, 1e-3f);
    const Squeeze atR = landmarkSqueeze({0.0f, r}, r, s, zeta);
    EXPECT_NEAR(r + atR.translationM.y, s * r, 1e-4f); // the footprint edge goes to the scaled edge
    // Thesis formula for zeta = 2: n(v)(s r + (|v| - r) s / (zeta s - 1)).
    const Squeeze mid = landmarkSqueeze({25.0f, 0.0f}, r, s, zeta);
    EXPECT_NEAR(25.0f + mid.translationM.x, s * r + (25.0f - r) * s / (zeta * s - 1.0f), 1e-4f);
    EXPECT_NEAR(mid.scale, 25.0f / 40.0f, 1e-6f);
    EXPECT_FALSE(landmarkSqueeze({5.0f, 0.0f}, r, 1.0f, zeta).inside); // s = 1: no zone
}

TEST(LandmarksTest, ABlockKnowsTheOneZoneThatMayClipIt) {
    // Two enlarged landmarks 100 m apart, zones of 2 * 2 * 10 = 40 m: a block meeting only the
    // second zone names it (1 + its index: one test a fragment), a block spanning both says
    // "any", a block beyond both none, and a building in a zone is squeezed, never flagged.
    pack::Manifest m;
    m.origin.boundsM = {-500, -500, 500, 500};
    auto feature = [&](std::uint32_t id, pack::FeatureKind kind, std::array<float, 4> b) {
        pack::Feature f;
        f.id = id, f.kind = kind, f.boundsM = b, f.heightM = 10.0f;
        m.features.push_back(f);
    };
    feature(1, pack::FeatureKind::Block, {120, -10, 160, 10});  // the second zone only
    feature(2, pack::FeatureKind::Block, {20, -10, 80, 10});    // both
    feature(3, pack::FeatureKind::Block, {300, 300, 320, 320}); // neither
    feature(4, pack::FeatureKind::Building, {95, -5, 105, 5});  // inside the second zone
    const FeatureTable features(m);
    LandmarkOptions o;
    o.zeta = 2.0f;
    std::vector<LandmarkState> active(2);
    active[0].centreEnu = {0.0f, 0.0f}, active[1].centreEnu = {100.0f, 0.0f};
    for (LandmarkState &l : active)
        l.radiusM = 10.0f, l.scale = 2.0f, l.featureId = 99; // a landmark outside the table
    DeformationTexture t(features.idCount());
    t.compute(active, features, o);
    EXPECT_EQ(t.texel(1)[3], 2.0f);
    EXPECT_EQ(t.texel(2)[3], float(LOAMAP_ANY_ZONE));
    EXPECT_EQ(t.texel(3)[3], 0.0f);
    EXPECT_EQ(t.texel(4)[3], 0.0f);
    EXPECT_LT(t.texel(4)[2], 1.0f); // squeezed
}
