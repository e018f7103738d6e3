// SPDX-License-Identifier: MIT
// The pure rooms of the runtime, without a GL context: culling, LOA selection, view
// animation, landmark frame, terrain LOD and the lens mask.
#include "landmarks/LandmarkFrame.h"
#include "loa/LoaSelection.h"
#include "render/GroundPass.h"
#include "terrain/DrapeTexture.h"
#include "terrain/LensMask.h"
#include "terrain/TerrainLod.h"
#include "view/Culling.h"
#include "view/ViewAnimation.h"

#include <loamap/Camera.h>

#include <gtest/gtest.h>

#include <set>

using namespace loamap;

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

pack::TileEntry tile(std::uint32_t loa, std::array<float, 6> bounds, std::uint32_t level = 0,
                     std::uint32_t x = 0, std::uint32_t y = 0) {
    pack::TileEntry t;
    t.loa = t.lastLoa = loa, t.level = level, t.x = x, t.y = y, t.boundsM = bounds;
    return t;
}

Frustum frustumOf(const Camera &c) { return frustumPlanes(c.viewProjection(4.0 / 3.0)); }

} // namespace

TEST(CullingTest, BoxesInFrontAreInAndBehindAreOut) {
    const Camera cam = Camera::lookAt(glm::dvec3(0.0), 500.0, 45.0, 0.0); // looking north
    const Frustum f = frustumOf(cam);
    EXPECT_TRUE(boxInFrustum(f, {-10, -10, 0, 10, 10, 10}));
    EXPECT_FALSE(boxInFrustum(f, {-10, -5000, 0, 10, -4000, 10})); // far behind the eye
    EXPECT_FALSE(boxInFrustum(f, {5000, -10, 0, 5100, 10, 10}));   // far to the right
    // A box that straddles a plane is in.
    EXPECT_TRUE(boxInFrustum(f, {-10, -5000, 0, 10, 10, 10}));
}

TEST(CullingTest, BentBoxesFollowTheBend) {
    // Pitch 40: the top edge looks 17.5 degrees down; an 80 m tower 1 km ahead tops out ~11
    // degrees down, above the picture, until the bird's-eye bend bends it into view.
    const Camera cam = Camera::lookAt(glm::dvec3(0.0), 500.0, 40.0, 0.0);
    const Frustum f = frustumOf(cam);
    const std::array<float, 6> tower{-10, 990, 0, 10, 1010, 80};
    const Bend flat;
    EXPECT_FALSE(boxInFrustum(f, tower));
    EXPECT_FALSE(bentBoxInFrustum(f, tower, flat));
    const Bend bird = bendFor(cam, ViewMode::BirdsEye);
    ASSERT_TRUE(bird.active());
    EXPECT_TRUE(bentBoxInFrustum(f, tower, bird));
}

TEST(LoaSelectionTest, ContributionRisesHoldsAndFalls) {
    const loa::Range r{100, 200, 400, 600};
    EXPECT_EQ(loa::contribution(r, 50), 0.0f);
    EXPECT_FLOAT_EQ(loa::contribution(r, 150), 0.5f);
    EXPECT_EQ(loa::contribution(r, 300), 1.0f);
    EXPECT_FLOAT_EQ(loa::contribution(r, 500), 0.5f);
    EXPECT_EQ(loa::contribution(r, 700), 0.0f);
}

TEST(LoaSelectionTest, OverridesReplaceThePacksRanges) {
    pack::Manifest m;
    m.loas.resize(2);
    m.loas[0].rangeM = {0, 0, 500, 800};
    m.loas[1].rangeM = {500, 800, kInf, kInf};
    LoaOptions o;
    EXPECT_EQ(loa::rangeOf(m, o, 1), m.loas[1].rangeM);
    o.rangeOverrides = {{0, 0, 10, 20}, {10, 20, 30, 40}};
    EXPECT_EQ(loa::rangeOf(m, o, 1), (loa::Range{10, 20, 30, 40}));
}

TEST(LoaSelectionTest, TilesInViewMeetTheirLoaRange) {
    pack::Manifest m;
    m.loas.resize(2);
    m.loas[0].rangeM = {0, 0, 500, 800};
    m.loas[1].rangeM = {500, 800, kInf, kInf};
    // LOA0 and LOA1 tiles near the target and 3 km away; one terrain tile.
    m.tiles = {tile(0, {-50, -50, 0, 50, 50, 20}), tile(1, {-50, -50, 0, 50, 50, 20}),
               tile(0, {-50, 2950, 0, 50, 3050, 20}), tile(1, {-50, 2950, 0, 50, 3050, 20}),
               tile(pack::kTerrainLoa, {-50, -50, 0, 50, 50, 20})};
    const Camera cam =
        Camera::lookAt(glm::dvec3(0.0), 300.0, 10.0, 0.0); // the far tiles are in view
    const auto tiles = loa::cityTilesInView(m, {}, cam.eyeEnu, frustumOf(cam), Bend{});
    std::set<std::uint32_t> ids;
    for (const auto &t : tiles) {
        ids.insert(t.tile);
        EXPECT_LE(t.nearM, t.farM);
    }
    EXPECT_EQ(ids, (std::set<std::uint32_t>{0, 3})); // near: LOA0 only; far: LOA1 only
    EXPECT_TRUE(loa::meetsBlendZone(m.loas[1].rangeM, 600, 700));
    EXPECT_FALSE(loa::meetsBlendZone(m.loas[1].rangeM, 900, 2000));
    EXPECT_FALSE(loa::meetsBlendZone(m.loas[0].rangeM, 0, 400));
}

TEST(ViewAnimationTest, SwitchEasesFromTheShownBendToTheTarget) {
    const Camera cam = Camera::lookAt(glm::dvec3(0.0), 500.0, 30.0, 0.0);
    ViewOptions v;
    v.mode = ViewMode::BirdsEye;
    const Bend target = targetBend(cam, v);
    ASSERT_TRUE(target.active());
    ViewAnimation a;
    EXPECT_EQ(a.bendAt(target, 0.0, 0.4).angleRad, target.angleRad); // never started: the target
    a.start(Bend{}, 10.0);                                           // from flat, at t = 10 s
    EXPECT_NEAR(a.bendAt(target, 10.0, 0.4).angleRad, 0.0, 1e-12);   // no jump
    const double mid = a.bendAt(target, 10.2, 0.4).angleRad;
    EXPECT_NEAR(mid, 0.5 * target.angleRad, 1e-9); // smoothstep(0.5) = 0.5
    EXPECT_LT(a.bendAt(target, 10.1, 0.4).angleRad, mid);
    EXPECT_EQ(a.bendAt(target, 10.4, 0.4).angleRad, target.angleRad);
    EXPECT_FALSE(a.running(10.5, 0.4));
    EXPECT_EQ(a.bendAt(target, 10.0, 0.0).angleRad, target.angleRad); // 0 s: immediate
    v.bendAngleDeg = 20.0;
    EXPECT_NEAR(targetBend(cam, v).angleRad, glm::radians(20.0), 1e-12);
}

TEST(LandmarkFrameTest, SelectsByWeightAndOnlyAdvancingMovesOffsets) {
    // Two overlapping landmarks 30 m apart, far enough to be enhanced.
    std::vector<pack::Landmark> lms(3);
    for (std::size_t i = 0; i < lms.size(); ++i) {
        lms[i].featureId = std::uint32_t(i + 1);
        lms[i].centroidM = {float(i) * 30.0f, 0.0f};
        lms[i].radiusM = 10.0f;
        lms[i].heightM = 30.0f;
        lms[i].weight = float(i + 1);
        lms[i].dStartM = 200.0f;
        lms[i].dEndM = 5000.0f;
    }
    const Camera cam = Camera::lookAt(glm::dvec3(30.0, 0.0, 0.0), 1500.0, 60.0, 0.0);
    LandmarkOptions o;
    o.maxLandmarks = 2;
    LandmarkFrame f;
    f.evaluate(lms, o, cam.eyeEnu, frustumOf(cam), true);
    ASSERT_EQ(f.active().size(), 2u);
    EXPECT_EQ(f.active()[0].featureId, 3u); // heaviest first
    EXPECT_EQ(f.active()[1].featureId, 2u);
    EXPECT_GT(f.active()[0].scale, 1.0f);
    const auto offsetsAfterOne = f.active();
    // Picking (advance = false) repeats the last frame exactly and remembers nothing.
    for (int i = 0; i < 3; ++i)
        f.evaluate(lms, o, cam.eyeEnu, frustumOf(cam), false);
    for (std::size_t k = 0; k < 2; ++k)
        EXPECT_EQ(f.active()[k].offsetM, offsetsAfterOne[k].offsetM);
    f.evaluate(lms, o, cam.eyeEnu, frustumOf(cam), true);
    EXPECT_GT(glm::distance(f.active()[0].offsetM, offsetsAfterOne[0].offsetM),
              0.0f); // repulsion moves on
    const gl::LandmarkBlock b = f.block(o);
    EXPECT_EQ(b.count[0], 2);
    EXPECT_FLOAT_EQ(b.centre[0][3], f.active()[0].scale);
    o.enabled = false;
    f.evaluate(lms, o, cam.eyeEnu, frustumOf(cam), true);
    EXPECT_TRUE(f.active().empty());
}

TEST(LandmarkFrameTest, NoScaleCapByDefaultAndACapWhenAsked) {
    // One landmark (d_start 200 m, d_end 5 km) seen from 2 km: s = d / d_start = 10, which the
    // old silent cap of 4 cut; maxScale = 4 still caps it when an app asks.
    std::vector<pack::Landmark> lms(1);
    lms[0].featureId = 1;
    lms[0].radiusM = 10.0f;
    lms[0].heightM = 30.0f;
    lms[0].weight = 1.0f;
    lms[0].dStartM = 200.0f;
    lms[0].dEndM = 5000.0f;
    const Camera cam = Camera::lookAt(glm::dvec3(0.0), 2000.0, 90.0, 0.0); // d = 2000 m
    LandmarkOptions o;
    LandmarkFrame f;
    f.evaluate(lms, o, cam.eyeEnu, frustumOf(cam), true);
    ASSERT_EQ(f.active().size(), 1u);
    EXPECT_NEAR(f.active()[0].scale, 10.0f, 1e-3f);
    o.maxScale = 4.0f;
    f.evaluate(lms, o, cam.eyeEnu, frustumOf(cam), true);
    ASSERT_EQ(f.active().size(), 1u);
    EXPECT_FLOAT_EQ(f.active()[0].scale, 4.0f);
}

TEST(TerrainLodTest, RefinesNearTheCameraOnlyWhenChildrenAreResident) {
    pack::Manifest m;
    m.tiles.push_back(tile(pack::kTerrainLoa, {0, 0, 0, 1000, 1000, 100}, 0, 0, 0));
    for (std::uint32_t k = 0; k < 4; ++k) {
        const float x0 = 500.0f * float(k & 1), y0 = 500.0f * float(k >> 1);
        m.tiles.push_back(
            tile(pack::kTerrainLoa, {x0, y0, 0, x0 + 500, y0 + 500, 100}, 1, k & 1, k >> 1));
    }
    const TerrainLod lod(m);
    ASSERT_FALSE(lod.empty());
    const Camera cam = Camera::lookAt(glm::dvec3(250.0, 250.0, 0.0), 200.0, 60.0, 0.0);
    const Frustum f = frustumOf(cam);
    const Bend flat;
    const TerrainLod::View view{cam.eyeEnu, cam.fovYDeg, 768, 3.0, &f, &flat};
    std::set<std::uint32_t> resident{0};
    std::set<std::uint32_t> asked;
    auto request = [&](std::uint32_t t) {
        asked.insert(t);
        return resident.count(t) > 0;
    };
    auto failed = [](std::uint32_t) { return false; };
    auto sel = lod.select(view, request, failed);
    EXPECT_EQ(sel.tiles, std::vector<std::uint32_t>{0}); // children not resident: the parent
    EXPECT_GT(asked.size(), 1u);                         // ... and the children were asked for
    resident = {0, 1, 2, 3, 4};
    sel = lod.select(view, request, failed);
    ASSERT_FALSE(sel.tiles.empty()); // the visible children (the camera sees child 1 at least)
    EXPECT_EQ(sel.tiles.front(), 1u);
    for (std::uint32_t t : sel.tiles)
        EXPECT_NE(t, 0u) << "the parent is replaced by its children";
    EXPECT_EQ(sel.needed, std::uint32_t(sel.tiles.size()));
    // Far away, a cell covers less than the pixel error: the root alone.
    const Camera far = Camera::lookAt(glm::dvec3(500.0, 500.0, 0.0), 60000.0, 60.0, 0.0);
    const Frustum ff = frustumOf(far);
    const TerrainLod::View farView{far.eyeEnu, far.fovYDeg, 768, 3.0, &ff, &flat};
    EXPECT_EQ(lod.select(farView, request, failed).tiles, std::vector<std::uint32_t>{0});
}

TEST(LensMaskTest, TexelsFollowTheLensAndDistinctLensesDiffer) {
    const std::array<float, 4> bounds{0, 0, 2560, 2560}; // 10 m per texel
    const auto px = lensTexels({{1280.0, 1280.0}, 500.0, 0.0}, bounds);
    ASSERT_EQ(px.size(), std::size_t(kLensTexels) * kLensTexels);
    EXPECT_EQ(px[128 * kLensTexels + 128], 255);      // centre
    EXPECT_EQ(px[128 * kLensTexels + 128 + 60], 0);   // 600 m east
    EXPECT_EQ(px[128 * kLensTexels + 128 + 45], 255); // 450 m east
    // (1000, 0) and (0, 1) were one cache key before; they are different lenses.
    EXPECT_NE(lensTexels({{1000.0, 0.0}, 300.0, 50.0}, bounds),
              lensTexels({{0.0, 1.0}, 300.0, 50.0}, bounds));
    EXPECT_FALSE((Lens{{1000.0, 0.0}, 300.0, 50.0} == Lens{{0.0, 1.0}, 300.0, 50.0}));
}

// The drape texture's top view: the region's corners land on the texture's corners (x east to
// the right, y north up) and higher ground is nearer (smaller depth), so the road above an
// area wins the depth test.
TEST(DrapeTextureTest, TopViewMapsTheRegionOntoTheTexture) {
    const std::array<double, 4> r{-300.0, 100.0, 500.0, 900.0};
    const glm::dmat4 vp = drapeViewProjection(r, 50.0, 1200.0);
    auto ndc = [&](double x, double y, double z) {
        const glm::dvec4 c = vp * glm::dvec4(x, y, z, 1.0);
        return glm::dvec3(c) / c.w;
    };
    for (const double z : {50.0, 600.0, 1200.0}) {
        EXPECT_NEAR(ndc(r[0], r[1], z).x, -1.0, 1e-9);
        EXPECT_NEAR(ndc(r[0], r[1], z).y, -1.0, 1e-9);
        EXPECT_NEAR(ndc(r[2], r[3], z).x, 1.0, 1e-9);
        EXPECT_NEAR(ndc(r[2], r[3], z).y, 1.0, 1e-9);
        EXPECT_GT(ndc(0, 500, z).z, -1.0);
        EXPECT_LT(ndc(0, 500, z).z, 1.0);
    }
    EXPECT_LT(ndc(0, 500, 600.4).z, ndc(0, 500, 600.0).z);
}

// The ground grid covers the extent exactly, counter-clockwise from above, with cells of
// about 20 m (8..128 per side).
TEST(GroundPassTest, GridCoversTheExtent) {
    const std::array<double, 4> b{-1000.0, -500.0, 1000.0, 700.0};
    EXPECT_EQ(groundCells(b), 100);
    EXPECT_EQ(groundCells({0, 0, 10, 10}), 8);
    EXPECT_EQ(groundCells({0, 0, 1e5, 1e5}), 128);
    const GroundGrid g = groundGrid(b, 4);
    ASSERT_EQ(g.positions.size(), 25u);
    ASSERT_EQ(g.indices.size(), 4u * 4u * 6u);
    double area = 0.0;
    for (std::size_t t = 0; t < g.indices.size(); t += 3) {
        const glm::vec3 a = g.positions[g.indices[t]], p = g.positions[g.indices[t + 1]],
                        c = g.positions[g.indices[t + 2]];
        const double up = 0.5 * ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y));
        EXPECT_GT(up, 0.0);
        area += up;
    }
    EXPECT_NEAR(area, 2000.0 * 1200.0, 1.0);
}
