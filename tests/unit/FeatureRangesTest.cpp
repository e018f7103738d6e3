// SPDX-License-Identifier: MIT
// Per-feature draw ranges: runs of one feature's triangles, the CPU twin of the vertex stage's
// alpha, and the split into the opaque and translucent passes' ranges.
#include "scene/FeatureRanges.h"

#include "loa/LoaSelection.h"
#include "loa/SnapAnimation.h"

#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <vector>

using namespace loamap;

namespace {

constexpr float kInf = std::numeric_limits<float>::max();

// Triangles of features 5, 5, 7, 7, 7, 5: three runs.
std::vector<std::uint32_t> indicesOf(const std::vector<std::uint32_t> &triangleFeature) {
    std::vector<std::uint32_t> idx;
    for (std::size_t t = 0; t < triangleFeature.size(); ++t)
        for (int k = 0; k < 3; ++k)
            idx.push_back(std::uint32_t(3 * t + k));
    return idx;
}

} // namespace

TEST(FeatureRangesTest, RunsFollowTheFeatureOfEachTriangle) {
    std::vector<std::uint32_t> tri(40, 5);
    for (std::size_t t = 10; t < 30; ++t)
        tri[t] = 7;
    const auto idx = indicesOf(tri);
    const auto runs = featureRuns(idx, [&](std::uint32_t v) { return tri[v / 3]; });
    ASSERT_EQ(runs.size(), 3u);
    EXPECT_EQ(runs[0].feature, 5u);
    EXPECT_EQ(runs[0].range.first, 0u);
    EXPECT_EQ(runs[0].range.count, 30u);
    EXPECT_EQ(runs[1].feature, 7u);
    EXPECT_EQ(runs[1].range.first, 30u);
    EXPECT_EQ(runs[1].range.count, 60u);
    EXPECT_EQ(runs[2].range.first, 90u);
    EXPECT_EQ(runs[2].range.count, 30u);
    // Features alternating triangle by triangle: ranges would not pay, the tile is drawn whole.
    std::vector<std::uint32_t> mixed(40);
    for (std::size_t t = 0; t < mixed.size(); ++t)
        mixed[t] = std::uint32_t(t % 2);
    const auto idx2 = indicesOf(mixed);
    EXPECT_TRUE(featureRuns(idx2, [&](std::uint32_t v) { return mixed[v / 3]; }).empty());
}

TEST(FeatureRangesTest, AlphaTwinsTheVertexStage) {
    const std::vector<loa::Range> r = {
        {0, 0, 400, 600}, {400, 600, 1000, 1400}, {1000, 1400, kInf, kInf}};
    const FeatureSpan building{pack::FeatureKind::Building, 0, 0, 0};
    EXPECT_EQ(loa::featureAlpha(r, building, 300, 0.0f, TransitionMode::Alpha), 1.0f);
    EXPECT_FLOAT_EQ(loa::featureAlpha(r, building, 500, 0.0f, TransitionMode::Alpha), 0.5f);
    EXPECT_EQ(loa::featureAlpha(r, building, 500, 0.0f, TransitionMode::Vertical), 1.0f);
    EXPECT_EQ(loa::featureAlpha(r, building, 700, 0.0f, TransitionMode::Alpha), 0.0f);
    // Snapped: the dominant LOA only (ties go to the finer one).
    EXPECT_EQ(loa::dominantLoa(r, 500), 0u);
    EXPECT_EQ(loa::dominantLoa(r, 501), 1u);
    EXPECT_EQ(loa::featureAlpha(r, building, 450, 1.0f, TransitionMode::Alpha), 1.0f);
    EXPECT_EQ(loa::featureAlpha(r, building, 550, 1.0f, TransitionMode::Alpha), 0.0f);
    // Half way through the snap at rest: half way from the cross-fade to the dominant LOA.
    EXPECT_FLOAT_EQ(loa::featureAlpha(r, building, 500, 0.5f, TransitionMode::Alpha), 0.75f);
    EXPECT_FLOAT_EQ(loa::featureAlpha(r, building, 550, 0.5f, TransitionMode::Alpha), 0.125f);
    // A road stored once for LOA0..1: opaque across the inner transition, fading with LOA1.
    const FeatureSpan road{pack::FeatureKind::Road, 0, 1, 0};
    EXPECT_EQ(loa::featureAlpha(r, road, 500, 0.0f, TransitionMode::Alpha), 1.0f);
    EXPECT_FLOAT_EQ(loa::featureAlpha(r, road, 1200, 0.0f, TransitionMode::Alpha), 0.5f);
    // A coarser version exists: this one stops where LOA2 dominates, with no fade.
    const FeatureSpan finerRoad{pack::FeatureKind::Road, 0, 1, pack::kFeatureFlagCoarserVersion};
    EXPECT_EQ(loa::featureAlpha(r, finerRoad, 1150, 0.0f, TransitionMode::Alpha), 1.0f);
    EXPECT_EQ(loa::featureAlpha(r, finerRoad, 1250, 0.0f, TransitionMode::Alpha), 0.0f);
}

TEST(FeatureRangesTest, PassesGetTheirFeaturesAndNeighboursMerge) {
    // Runs of features 1..4 back to back; 1 and 2 opaque, 3 fading, 4 hidden.
    const std::vector<FeatureRun> runs = {{1, {0, 6}}, {2, {6, 3}}, {3, {9, 12}}, {4, {21, 3}}};
    const std::map<std::uint32_t, float> alpha = {{1, 1.0f}, {2, 1.0f}, {3, 0.4f}, {4, 0.0f}};
    auto alphaOf = [&](std::uint32_t f) { return alpha.at(f); };
    PassRanges p;
    passRanges(runs, alphaOf, false, p);
    ASSERT_EQ(p.opaque.size(), 1u); // 1 and 2 merged
    EXPECT_EQ(p.opaque[0].first, 0u);
    EXPECT_EQ(p.opaque[0].count, 9u);
    ASSERT_EQ(p.translucent.size(), 1u);
    EXPECT_EQ(p.translucent[0].first, 9u);
    EXPECT_EQ(p.translucent[0].count, 12u);
    // Near the shader's 0.999 threshold a feature goes to both passes; with a translucent style
    // colour every shown feature may blend.
    const std::map<std::uint32_t, float> edge = {{1, 0.999f}, {2, 1.0f}, {3, 0.4f}, {4, 0.0f}};
    passRanges(
        runs, [&](std::uint32_t f) { return edge.at(f); }, false, p);
    EXPECT_EQ(p.opaque.size(), 1u);
    EXPECT_EQ(p.translucent.size(), 2u);
    passRanges(runs, alphaOf, true, p);
    ASSERT_EQ(p.translucent.size(), 1u);
    EXPECT_EQ(p.translucent[0].count, 21u);
}

TEST(SnapAnimationTest, EasesToTheDominantLoaOnlyAfterTheCameraRests) {
    loa::SnapAnimation a;
    LoaOptions o; // still: < 0.5 % of the distance per frame for 0.3 s, then a 0.5 s ease
    const double dist = 1000.0;
    glm::dvec3 eye(0.0, 0.0, 1000.0);
    double t = 0.0;
    const double frame = 1.0 / 30.0;
    // Flying: 10 m a frame (1 %) keeps the cross-fade.
    for (int i = 0; i < 30; ++i, t += frame, eye.x += 10.0)
        EXPECT_EQ(a.advance(eye, dist, t, o), 0.0f);
    // At rest: nothing for 0.3 s, then a monotone ease to 1 within 0.5 s more, no jumps.
    float last = 0.0f;
    double reached = -1.0;
    const double restStart = t - frame;
    for (int i = 0; i < 60; ++i, t += frame) {
        const float s = a.advance(eye, dist, t, o);
        if (t - restStart < 0.3 - 1e-9) {
            EXPECT_EQ(s, 0.0f) << t;
        }
        EXPECT_GE(s, last);
        EXPECT_LT(s - last, 0.2f) << "a jump at " << t;
        if (s == 1.0f && reached < 0.0) reached = t - restStart;
        last = s;
    }
    EXPECT_NEAR(reached, 0.8, 2 * frame) << "rest 0.3 s + ease 0.5 s";
    // Drifting by 0.1 % of the distance a frame still counts as rest.
    eye.x += 1.0;
    EXPECT_EQ(a.advance(eye, dist, t, o), 1.0f);
    // Moving again eases back (twice as fast), without a jump.
    t += frame;
    eye.x += 20.0;
    const float back = a.advance(eye, dist, t, o);
    EXPECT_LT(back, 1.0f);
    EXPECT_GT(back, 0.8f);
    for (int i = 0; i < 20; ++i, t += frame, eye.x += 20.0)
        last = a.advance(eye, dist, t, o);
    EXPECT_EQ(last, 0.0f);
}
