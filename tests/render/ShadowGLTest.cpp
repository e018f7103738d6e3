// SPDX-License-Identifier: MIT
// Depth cues (thesis 3.9.3): the sun's shadows from the depth map and the contact shade. A lone
// tower's shadow lies where the sun's direction and its height put it; hills cast on hills; a
// real city only darkens; the id pass is the same with and without; the map is reused while
// nothing it shows changes. Real data: the sample (© OpenStreetMap contributors, ODbL) and
// Montserrat's SRTM tile (public domain).
#include "RenderHarness.h"
#include "TestPacks.h"
#include "shadow/ShadowMap.h"

#include <loamap/MapRenderer.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace loamap;
using loamap::testing::inspect;

namespace {

constexpr int W = 320, H = 240;

class ShadowGLTest : public test::GlTest {};

float luminance(const std::vector<std::uint8_t> &px, int x, int y) {
    const std::size_t i = (std::size_t(y) * W + std::size_t(x)) * 4;
    return (0.299f * px[i] + 0.587f * px[i + 1] + 0.114f * px[i + 2]) / 255.0f;
}

// Mean luminance in a 5 x 5 square about the screen point of `p`.
float luminanceAt(MapRenderer &map, const std::vector<std::uint8_t> &px, glm::dvec3 p) {
    const glm::dvec3 s = map.viewProbe().toScreen(map.camera(), p, {W, H});
    const int cx = int(std::lround(s.x)), cy = int(std::lround(s.y));
    EXPECT_TRUE(cx >= 2 && cy >= 2 && cx < W - 2 && cy < H - 2) << "off screen";
    float sum = 0.0f;
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx)
            sum += luminance(px, std::clamp(cx + dx, 0, W - 1), std::clamp(cy + dy, 0, H - 1));
    return sum / 25.0f;
}

struct Compared {
    int darker = 0, brighter = 0, pixels = 0;
};

// Pixels darker / brighter in `on` than in `off` by more than `by` in luminance.
Compared compare(const std::vector<std::uint8_t> &off, const std::vector<std::uint8_t> &on,
                 float by) {
    Compared c;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x, ++c.pixels) {
            const float d = luminance(on, x, y) - luminance(off, x, y);
            c.darker += d < -by;
            c.brighter += d > by;
        }
    return c;
}

MapOptions quiet(DepthCues cues) {
    MapOptions o;
    o.labels.enabled = false;
    o.landmarks.enabled = false; // nothing enlarged or easing in
    o.style.depthCues = cues;
    return o;
}

} // namespace

// The sun's frame: the covered cylinder lies inside the map's clip square and depth range, the
// lookup is its [0, 1] twin, and a camera panning less than the snapping step keeps the map.
TEST(SunViewTest, TheCylinderFitsTheMapAndSmallPansKeepIt) {
    const glm::dvec3 sunDir(-0.4, -0.6, 0.7);
    const SunView v = sunView(sunDir, {100.0, 50.0}, 800.0, -10.0, 300.0, 1024);
    for (int k = 0; k < 64; ++k) {
        const double a = k * 2.0 * M_PI / 64.0;
        for (const double z : {-10.0, 300.0}) {
            const glm::dvec4 p(100.0 + 800.0 * std::cos(a), 50.0 + 800.0 * std::sin(a), z, 1.0);
            const glm::dvec4 c = v.viewProj * p, u = v.lookup * p;
            EXPECT_LE(std::abs(c.x), 1.0);
            EXPECT_LE(std::abs(c.y), 1.0);
            EXPECT_LE(std::abs(c.z), 1.0);
            EXPECT_NEAR(u.x, 0.5 * c.x + 0.5, 1e-9);
            EXPECT_NEAR(u.z, 0.5 * c.z + 0.5, 1e-9);
        }
    }
    // A texel: the window over 1024 texels spans a little more than the disc across.
    EXPECT_GT(v.texelM * 1024.0, 1600.0);
    EXPECT_LT(v.texelM * 1024.0, 1600.0 * 1.25);
    // Points along the sun's ray share their uv: the ray from the sun is one texel.
    const glm::dvec4 a = v.lookup * glm::dvec4(120.0, 40.0, 0.0, 1.0);
    const glm::dvec4 b = v.lookup * glm::dvec4(glm::dvec3(120.0, 40.0, 0.0) + 100.0 * sunDir, 1.0);
    EXPECT_NEAR(a.x, b.x, 1e-9);
    EXPECT_NEAR(a.y, b.y, 1e-9);
    EXPECT_LT(b.z, a.z) << "nearer the sun is less deep";
    EXPECT_EQ(sunView(sunDir, {100.0 + 20.0, 50.0 - 20.0}, 800.0, -10.0, 300.0, 1024), v)
        << "a pan under radius / 32 keeps the map";
    EXPECT_NE(sunView(sunDir, {100.0 + 60.0, 50.0}, 800.0, -10.0, 300.0, 1024), v);
    // The disc grows with the camera's distance in quarter octaves, up to the cap.
    EXPECT_EQ(shadowRadiusM(900.0, 1e9), shadowRadiusM(950.0, 1e9));
    EXPECT_GE(shadowRadiusM(1000.0, 1e9), 2000.0);
    EXPECT_LT(shadowRadiusM(1000.0, 1e9), 2000.0 * 1.19);
    EXPECT_EQ(shadowRadiusM(1e6, 3000.0), 3000.0);
}

// A lone 100 m tower on flat ground, seen from straight above: its shadow starts at its foot
// on the side away from the sun and ends h |L_xy| / L_z away (103 m for the default sun). On
// the paper ground the shadow takes the share of light a lit flat surface loses there.
TEST_F(ShadowGLTest, ALoneTowersShadowLiesAwayFromTheSunAsLongAsItsHeightMakesIt) {
    prep::SourceData d;
    d.boundsM = {0, 0, 1000, 1000};
    d.buildings = {test::rectBuilding(1, 490, 490, 510, 510, 100)};
    auto pack = test::packFrom(d);
    ASSERT_TRUE(pack);
    tools::Headless *h = target(W, H);
    const glm::dvec3 c(500.0, 500.0, 0.0);
    const Camera camera = Camera::lookAt(c, 700.0, 90.0, 0.0);
    std::vector<std::uint8_t> px[2];
    for (int k = 0; k < 2; ++k) {
        auto map = MapRenderer::create(pack, quiet(k ? DepthCues::Shadows : DepthCues::Off));
        ASSERT_TRUE(map);
        (*map)->setCamera(camera);
        px[k] = test::renderRgba(*h, **map, W, H);
    }
    test::saveOutput("shadow_tower", tools::Image{W, H, px[1]});
    auto map = MapRenderer::create(pack, quiet(DepthCues::Shadows));
    ASSERT_TRUE(map);
    (*map)->setCamera(camera);
    const MapStyle style;
    const glm::dvec3 l = glm::normalize(glm::dvec3(style.towardsLightEnu));
    const glm::dvec2 away = -glm::normalize(glm::dvec2(l)); // the shadow's direction
    const double length = 100.0 * glm::length(glm::dvec2(l)) / l.z;
    const double foot = 10.0 / std::max(std::abs(away.x), std::abs(away.y)); // the wall's
    const auto ground = [&](double along) { return c + glm::dvec3(away * along, 0.0); };
    const double a = std::max(double(style.ambient), 0.0), up = l.z;
    const double expected = (a + (1 - a) * up * (1 - style.shadowStrength)) / (a + (1 - a) * up);
    for (const double t : {0.3, 0.6, 0.85}) {
        SCOPED_TRACE(t);
        const glm::dvec3 p = ground(foot + t * (length - foot));
        EXPECT_NEAR(luminanceAt(**map, px[1], p) / luminanceAt(**map, px[0], p), expected, 0.06)
            << "in the shadow";
    }
    for (const double along : {foot + length + 25.0, -(foot + 0.5 * length)}) {
        SCOPED_TRACE(along);
        const glm::dvec3 p = ground(along);
        EXPECT_NEAR(luminanceAt(**map, px[1], p), luminanceAt(**map, px[0], p), 0.01)
            << "beyond its end, or on the sun's side";
    }
}

// Hills cast on hills: with a low sun from the east, Montserrat's ridges throw shadows on
// slopes that face the sun (their own light would be full); the steep sides turned away are
// dark without any map. The terrain only darkens.
TEST_F(ShadowGLTest, HillsCastOnHillsUnderALowSun) {
    auto pack = test::montserratWith({}, "montserrat");
    ASSERT_TRUE(pack);
    tools::Headless *h = target(W, H);
    std::vector<std::uint8_t> px[2];
    for (int k = 0; k < 2; ++k) {
        MapOptions o = quiet(k ? DepthCues::Shadows : DepthCues::Off);
        o.terrain.mode = TerrainMode::Smooth;
        o.terrain.style = TerrainStyle::Shaded;
        o.style.towardsLightEnu = {1.0f, 0.0f, 0.2f}; // 11 degrees up, in the east
        auto map = MapRenderer::create(pack, o);
        ASSERT_TRUE(map);
        (*map)->setCamera(Camera::lookAt(glm::dvec3(0.0, 0.0, 600.0), 6000.0, 50.0, 0.0));
        px[k] = test::renderRgba(*h, **map, W, H);
    }
    const Compared c = compare(px[0], px[1], 0.05f);
    test::saveOutput("shadow_hills", tools::Image{W, H, px[1]});
    EXPECT_GT(c.darker, c.pixels / 50) << "no hill casts";
    EXPECT_LT(c.brighter, c.pixels / 1000);
}

// On the sample city: shadows and the contact shade only darken, the contact shade draws no
// map, and the id pass (picking) is the same with every cue.
TEST_F(ShadowGLTest, OnARealCityCuesOnlyDarkenAndPickingIsUnchanged) {
    tools::Headless *h = target(W, H);
    const Camera camera = Camera::lookAt(glm::dvec3(0.0), 600.0, 45.0, 20.0);
    std::vector<std::uint8_t> px[3], ids[3];
    std::uint64_t renders[3] = {};
    for (int k = 0; k < 3; ++k) {
        auto map = MapRenderer::create(test::monaco(), quiet(DepthCues(k)));
        ASSERT_TRUE(map);
        (*map)->setCamera(camera);
        px[k] = test::renderRgba(*h, **map, W, H);
        ids[k] = inspect(**map).renderIds(W, H);
        renders[k] = inspect(**map).shadowRenders();
    }
    EXPECT_EQ(renders[0], 0u);
    EXPECT_EQ(renders[1], 0u) << "the contact shade needs no map";
    EXPECT_GE(renders[2], 1u);
    for (int k = 1; k < 3; ++k) {
        SCOPED_TRACE(k);
        EXPECT_EQ(ids[k], ids[0]);
        const Compared c = compare(px[0], px[k], 0.03f);
        EXPECT_LT(c.brighter, c.pixels / 1000);
        EXPECT_GT(c.darker, c.pixels / (k == 1 ? 200 : 20));
    }
    EXPECT_GT(compare(px[1], px[2], 0.03f).darker, px[0].size() / 4 / 200)
        << "the sun's shadows add to the walls' feet";
    test::saveOutput("shadow_monaco", tools::Image{W, H, px[2]});
}

// The map is drawn again only when what it shows may change: a still frame reuses it (the
// same picture), a moved camera or a new option draws it anew.
TEST_F(ShadowGLTest, TheMapIsReusedWhileNothingItShowsChanges) {
    tools::Headless *h = target(W, H);
    MapOptions o = quiet(DepthCues::Shadows);
    auto map = MapRenderer::create(test::monaco(), o);
    ASSERT_TRUE(map);
    (*map)->setCamera(Camera::lookAt(glm::dvec3(0.0), 900.0, 45.0, 20.0));
    const auto first = test::renderRgba(*h, **map, W, H);
    const std::uint64_t drawn = inspect(**map).shadowRenders();
    EXPECT_GE(drawn, 1u);
    EXPECT_EQ(test::renderRgba(*h, **map, W, H), first);
    EXPECT_EQ(inspect(**map).shadowRenders(), drawn) << "a still frame drew the map again";
    (*map)->setCamera(Camera::lookAt(glm::dvec3(0.0), 900.0, 45.0, 30.0));
    (void)test::renderRgba(*h, **map, W, H);
    EXPECT_GT(inspect(**map).shadowRenders(), drawn);
    const std::uint64_t moved = inspect(**map).shadowRenders();
    o.style.shadowStrength = 0.9f;
    ASSERT_TRUE((*map)->setOptions(o));
    (void)test::renderRgba(*h, **map, W, H);
    EXPECT_GT(inspect(**map).shadowRenders(), moved);
    o.style.shadowStrength = 1.5f;
    EXPECT_FALSE((*map)->setOptions(o)) << "strength 0..1";
}
