// SPDX-License-Identifier: MIT
// Ear clipping in integer coordinates (pack::earClip, earClipPolygon): the caps the prism
// decoder makes itself, and the proofs the writer checks them with.
#include <loamap/pack/EarClip.h>

#include <gtest/gtest.h>

#include <vector>

using namespace loamap;

TEST(EarClipTest, ClipsConvexConcaveAndCollinearRings) {
    using pack::IntPoint;
    const std::vector<IntPoint> square = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    auto t = pack::earClip(square);
    EXPECT_EQ(t.size(), 6u);
    EXPECT_TRUE(pack::coversRing(square, t));
    const std::vector<IntPoint> ell = {{0, 0}, {30, 0}, {30, 10}, {10, 10}, {10, 30}, {0, 30}};
    t = pack::earClip(ell);
    EXPECT_EQ(t.size(), 12u);
    EXPECT_TRUE(pack::coversRing(ell, t));
    // A vertex in the middle of an edge.
    const std::vector<IntPoint> mid = {{0, 0}, {5, 0}, {10, 0}, {10, 10}, {0, 10}};
    t = pack::earClip(mid);
    EXPECT_TRUE(pack::coversRing(mid, t));
    EXPECT_EQ(t.size(), 9u);
    // A bow tie (self-intersecting) is never accepted as covered.
    const std::vector<IntPoint> bow = {{0, 0}, {10, 10}, {10, 0}, {0, 10}};
    EXPECT_FALSE(pack::coversRing(bow, pack::earClip(bow)));
    // Wrong triangulations of the right area: one triangle twice; two overlapping ones.
    EXPECT_FALSE(pack::coversRing(square, std::vector<std::uint32_t>{0, 1, 2, 0, 1, 2}));
    EXPECT_FALSE(pack::coversRing(square, std::vector<std::uint32_t>{0, 1, 2, 1, 2, 3}));
}

// Holes are bridged to the outer ring, then clipped: a courtyard, two holes side by side, a
// hole whose nearest outer vertex it cannot see (another hole is in the way); every result is
// proved by coversPolygon (area: the outer ring's minus the holes'). A hole crossing the outer
// ring is never accepted.
TEST(EarClipTest, BridgesHolesAndClipsThePolygon) {
    using pack::IntPoint;
    auto area = [](const std::vector<IntPoint> &p, const std::vector<std::uint32_t> &t) {
        std::int64_t a = 0;
        for (std::size_t k = 0; k < t.size(); k += 3)
            a += (p[t[k + 1]][0] - p[t[k]][0]) * (p[t[k + 2]][1] - p[t[k]][1]) -
                 (p[t[k + 1]][1] - p[t[k]][1]) * (p[t[k + 2]][0] - p[t[k]][0]);
        return a / 2;
    };
    const std::vector<IntPoint> yard = {{0, 0},   {30, 0},  {30, 30}, {0, 30},
                                        {10, 10}, {10, 20}, {20, 20}, {20, 10}};
    const std::vector<std::uint32_t> yardCounts = {4, 4};
    auto t = pack::earClipPolygon(yard, yardCounts);
    ASSERT_FALSE(t.empty());
    EXPECT_TRUE(pack::coversPolygon(yard, yardCounts, t));
    EXPECT_EQ(area(yard, t), 900 - 100);
    const std::vector<IntPoint> two = {{0, 0},   {50, 0}, {50, 20}, {0, 20},  {10, 5},  {10, 15},
                                       {20, 15}, {20, 5}, {30, 5},  {30, 15}, {40, 15}, {40, 5}};
    const std::vector<std::uint32_t> twoCounts = {4, 4, 4};
    t = pack::earClipPolygon(two, twoCounts);
    ASSERT_FALSE(t.empty());
    EXPECT_TRUE(pack::coversPolygon(two, twoCounts, t));
    EXPECT_EQ(area(two, t), 1000 - 200);
    // The east hole's nearest outer vertices lie behind the long west hole.
    const std::vector<IntPoint> behind = {{0, 0},   {100, 0}, {100, 100}, {0, 100},
                                          {5, 5},   {5, 95},  {10, 95},   {10, 5},
                                          {20, 40}, {20, 60}, {30, 60},   {30, 40}};
    t = pack::earClipPolygon(behind, twoCounts);
    ASSERT_FALSE(t.empty());
    EXPECT_TRUE(pack::coversPolygon(behind, twoCounts, t));
    EXPECT_EQ(area(behind, t), 10000 - 450 - 200);
    const std::vector<IntPoint> crossing = {{0, 0}, {10, 0}, {10, 10}, {0, 10},
                                            {5, 2}, {5, 8},  {15, 8},  {15, 2}};
    EXPECT_FALSE(
        pack::coversPolygon(crossing, yardCounts, pack::earClipPolygon(crossing, yardCounts)));
    // The outer ring alone does not cover a polygon with a hole.
    EXPECT_FALSE(
        pack::coversPolygon(yard, yardCounts, std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
}

// A large block outline (a comb of 3,000 vertices: every other vertex reflex) is clipped within
// the budget; beyond kMaxEarClipVertices the decoder does not try (the caps are stored).
TEST(EarClipTest, LargeRingsAreClippedUpToTheLimit) {
    using pack::IntPoint;
    auto comb = [](int teeth) {
        std::vector<IntPoint> r;
        for (int i = 0; i < teeth; ++i) // along the bottom, teeth pointing down
            r.push_back({std::int64_t(10 * i), i % 2 ? 0 : -30});
        r.push_back({std::int64_t(10 * teeth), 100});
        r.push_back({0, 100});
        return r;
    };
    const std::vector<IntPoint> big = comb(2998);
    ASSERT_EQ(big.size(), 3000u);
    const auto t = pack::earClip(big);
    ASSERT_FALSE(t.empty());
    EXPECT_TRUE(pack::coversRing(big, t));
    EXPECT_TRUE(pack::earClip(comb(int(pack::kMaxEarClipVertices))).empty());
}
