// SPDX-License-Identifier: MIT
// Terrain on the GPU: the stepped real DEM has no holes, gamma 0 is the smooth surface, a
// golden per style.
#include "RenderHarness.h"
#include "TestPacks.h"
#include "io/DemReader.h"
#include "io/LocalFrame.h"

#include <loamap/Isocontours.h>
#include <loamap/MapRenderer.h>
#include <loamap/pack/PackWriter.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

using namespace loamap;
using loamap::testing::inspect;

class TerrainGLTest : public test::GlTest {};

namespace {

// Montserrat alone: hilly, no city.
const std::shared_ptr<const pack::PackReader> &montserrat() {
    static std::shared_ptr<const pack::PackReader> p = test::montserratWith({}, "montserrat");
    return p;
}

// Renders the Montserrat pack in colour and reads it back.
std::vector<std::uint8_t> renderTerrain(tools::Headless *h, const MapOptions &o, const Camera &cam,
                                        int w, int height) {
    MapOptions surface = o;
    surface.labels.enabled = false; // the surface itself (LabelGLTest covers altitude labels)
    auto map = MapRenderer::create(montserrat(), surface);
    EXPECT_TRUE(map);
    (*map)->setCamera(cam);
    return test::renderRgba(*h, **map, w, height);
}

MapOptions stepped(int levels, TerrainStyle style) {
    MapOptions o;
    o.terrain.mode = TerrainMode::Stepped;
    o.terrain.levels = levels;
    o.terrain.style = style;
    o.terrain.gamma = 1.0;
    return o;
}

} // namespace

TEST_F(TerrainGLTest, SteppedTopViewHasNoHolesAtAnyLevelCount) {
    constexpr int W = 200, H = 160;
    target(W, H);
    const Camera top =
        Camera::lookAt(glm::dvec3(0.0), 9000.0, 90.0, 0.0); // the whole terrain in view
    const auto &b = montserrat()->manifest().terrain.boundsM;
    for (int levels : {10, 50, 150}) {
        auto map = MapRenderer::create(montserrat(), stepped(levels, TerrainStyle::Tinted));
        ASSERT_TRUE(map);
        (*map)->setCamera(top);
        const auto ids = inspect(**map).renderIds(W, H);
        // Pixels whose centre is inside the terrain's projected rectangle (1 px margin).
        const glm::dvec3 a = top.projectToPixel(glm::dvec3(b[0], b[1], 0.0), W, H);
        const glm::dvec3 c = top.projectToPixel(glm::dvec3(b[2], b[3], 0.0), W, H);
        int inside = 0, background = 0;
        ASSERT_GT(std::min(a.x, c.x), 0.0);
        ASSERT_LT(std::max(a.x, c.x), double(W));
        ASSERT_GT(std::min(a.y, c.y), 0.0);
        ASSERT_LT(std::max(a.y, c.y), double(H));
        for (int y = int(std::min(a.y, c.y)) + 2; y < int(std::max(a.y, c.y)) - 1; ++y)
            for (int x = int(std::min(a.x, c.x)) + 2; x < int(std::max(a.x, c.x)) - 1; ++x) {
                ++inside;
                const std::uint8_t *p = ids.data() + (std::size_t(y) * W + x) * 4;
                if ((p[0] | p[1] | p[2]) == 0) ++background;
            }
        EXPECT_GT(inside, 8000) << levels;
        EXPECT_EQ(background, 0) << levels << " levels: holes in the stepped terrain";
    }
}

TEST_F(TerrainGLTest, GammaZeroMatchesTheSmoothRender) {
    constexpr int W = 200, H = 150;
    tools::Headless *h = target(W, H);
    const Camera cam = Camera::lookAt(glm::dvec3(0.0), 6000.0, 40.0, 30.0);
    auto render = [&](const MapOptions &o) {
        return tools::Image{W, H, renderTerrain(h, o, cam, W, H)};
    };
    MapOptions smooth;
    smooth.terrain.style = TerrainStyle::Hypsometric;
    MapOptions g0 = stepped(20, TerrainStyle::Hypsometric);
    g0.terrain.gamma = 0.0;
    const tools::Image a = render(smooth), b = render(g0),
                       c = render(stepped(20, TerrainStyle::Hypsometric));
    int differ = 0, differStepped = 0;
    for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
        int d = 0, e = 0;
        for (int k = 0; k < 3; ++k)
            d = std::max(d, std::abs(int(a.rgba[i + k]) - int(b.rgba[i + k]))),
            e = std::max(e, std::abs(int(a.rgba[i + k]) - int(c.rgba[i + k])));
        differ += d > 4 ? 1 : 0;
        differStepped += e > 4 ? 1 : 0;
    }
    // The treads split the grid triangles, so a few edge pixels round differently and the
    // interpolated normals differ slightly at tread corners: within 4/255 almost everywhere.
    EXPECT_LT(differ, W * H / 200) << "gamma 0 must look like the smooth terrain";
    EXPECT_GT(differStepped, W * H / 20) << "gamma 1 must not";
}

TEST_F(TerrainGLTest, GoldenPerStyle) {
    constexpr int W = 240, H = 180;
    tools::Headless *h = target(W, H);
    const Camera cam = Camera::lookAt(glm::dvec3(0.0), 6500.0, 45.0, 20.0);
    const std::pair<const char *, TerrainStyle> styles[] = {
        {"terrain_shaded", TerrainStyle::Shaded},
        {"terrain_hypsometric", TerrainStyle::Hypsometric},
        {"terrain_tinted", TerrainStyle::Tinted},
        {"terrain_tanaka", TerrainStyle::Tanaka}};
    for (const auto &[name, style] : styles) {
        MapOptions o = stepped(15, style);
        o.labels.enabled = false; // the goldens are the surface's
        auto map = MapRenderer::create(montserrat(), o);
        ASSERT_TRUE(map);
        (*map)->setCamera(cam);
        h->context.bindTarget();
        const FrameStats st = inspect(**map).renderComplete(W, H);
        EXPECT_GT(st.terrainTriangles, 0u);
        tools::Image img{W, H, h->context.readRgba()};
        // Walls a pixel wide at grazing angles flip between SIMD paths of llvmpipe.
        EXPECT_TRUE(test::matchesGolden(name, img, {.perChannel = 6, .maxDifferingPixels = 250}))
            << name;
    }
}

TEST_F(TerrainGLTest, LensAndDistanceGamma) {
    constexpr int W = 160, H = 120;
    tools::Headless *h = target(W, H);
    // With a lens around the summit, pixels there change with the lens, far ones do not.
    const Camera top = Camera::lookAt(glm::dvec3(0.0), 7000.0, 90.0, 0.0);
    auto render = [&](const MapOptions &o) { return renderTerrain(h, o, top, W, H); };
    MapOptions smooth = stepped(20, TerrainStyle::Tinted);
    smooth.terrain.gamma = 0.0;
    MapOptions lens = stepped(20, TerrainStyle::Tinted);
    lens.terrain.gammaMode = GammaMode::Lens;
    lens.terrain.lensCentreEnu = glm::dvec2(-2500.0, 0.0);
    lens.terrain.lensRadiusM = 1200.0;
    const auto a = render(smooth), b = render(lens);
    // Summed RGB difference of two renders in the 7x7 pixels around ground point (x, y).
    auto changed = [&](const std::vector<std::uint8_t> &x0, const std::vector<std::uint8_t> &x1,
                       double x, double y) {
        const glm::dvec3 p = top.projectToPixel(glm::dvec3(x, y, 0.0), W, H);
        int d = 0;
        for (int dy = -3; dy <= 3; ++dy)
            for (int dx = -3; dx <= 3; ++dx) {
                const std::size_t i =
                    (std::size_t(int(p.y) + dy) * W + std::size_t(int(p.x) + dx)) * 4;
                for (int k = 0; k < 3; ++k)
                    d += std::abs(int(x0[i + k]) - int(x1[i + k]));
            }
        return d;
    };
    EXPECT_EQ(changed(a, b, 3000.0, 2000.0), 0) << "outside the lens stays smooth";
    EXPECT_GT(changed(a, b, -2500.0, 0.0), 0) << "inside the lens is stepped";

    // Distance mode: smooth nearer than gammaNearM, stepped beyond gammaFarM. From the top view
    // the centre is at most 7000 m - min height away and the corner region at least
    // sqrt(r^2 + (7000 m - max height)^2), whatever the DEM.
    const auto &t = montserrat()->manifest().terrain;
    MapOptions byDistance = stepped(20, TerrainStyle::Tinted);
    byDistance.terrain.gammaMode = GammaMode::Distance;
    byDistance.terrain.gammaNearM = 7000.0 - t.minM + 1.0;
    byDistance.terrain.gammaFarM = std::hypot(std::hypot(3700.0, 2700.0), 7000.0 - t.maxM);
    ASSERT_GT(byDistance.terrain.gammaFarM, byDistance.terrain.gammaNearM + 100.0);
    const auto c = render(byDistance);
    EXPECT_EQ(changed(a, c, 0.0, 0.0), 0) << "near the camera stays smooth";
    EXPECT_GT(changed(a, c, 3700.0, 2700.0), 0) << "far from the camera is stepped";
}

TEST_F(TerrainGLTest, LoaDistancesAreMeasuredToTheGroundNotToSeaLevel) {
    // Buildings scattered over Montserrat; the one on the highest ground (~1 km up) seen from
    // 300 m above it is in LOA0's range (d_end 600 m) only when distances are measured to its
    // ground: measured to height 0 it would be ~1.3 km away, where LOA1's block stands instead.
    std::vector<prep::Building> buildings;
    std::int64_t osm = 1;
    for (double x = -3500; x <= 3500; x += 1000)
        for (double y = -2500; y <= 2500; y += 1000, ++osm)
            buildings.push_back(test::rectBuilding(osm, x - 15, y - 15, x + 15, y + 15, 20));
    auto pack = test::montserratWith(std::move(buildings), "montserrat-buildings");
    ASSERT_TRUE(pack);
    const pack::Manifest &m = pack->manifest();
    const pack::Feature *high = nullptr;
    for (const pack::Feature &f : m.features)
        if (f.kind == pack::FeatureKind::Building && (!high || f.baseM > high->baseM)) high = &f;
    ASSERT_NE(high, nullptr);
    ASSERT_GT(high->baseM, 900.0f) << "no building on high ground";
    const glm::dvec3 at(0.5 * (high->boundsM[0] + high->boundsM[2]),
                        0.5 * (high->boundsM[1] + high->boundsM[3]), high->baseM);
    constexpr int W = 64, H = 64;
    tools::Headless *h = target(W, H);
    MapOptions o;
    o.landmarks.enabled = false;
    auto map = MapRenderer::create(pack, o);
    ASSERT_TRUE(map);
    (*map)->setCamera(Camera::lookAt(at, 300.0, 90.0, 0.0));
    const auto ids = inspect(**map).renderIds(W, H);
    EXPECT_EQ(test::idAt(ids, W, W / 2, H / 2), high->id) << "the building (LOA0), not its block";
    // In the LOA0/1 blend zone on that hill the per-feature draw ranges, weighed on the CPU
    // with the same ground distances, draw exactly what whole tiles draw.
    (*map)->setCamera(Camera::lookAt(at, 520.0, 60.0, 0.0));
    auto colour = [&](bool ranges) {
        o.loa.featureRanges = ranges;
        EXPECT_TRUE((*map)->setOptions(o));
        return test::renderRgba(*h, **map, W, H);
    };
    EXPECT_EQ(colour(true), colour(false));
}

// Stepped terrain and the city: roads lie on the surface that is drawn. A straight
// 24 m road across Montserrat (y = 0), seen from 1 km straight above a point 250 m south of it:
// a point's row depends on its height, so each column's road centre tells which surface the
// road lies on: draped as geometry it follows the smooth surface through (and over) the treads;
// painted through the drape texture it follows the treads, at gamma 1 and 0.5.
TEST_F(TerrainGLTest, RoadsLieOnTheSteppedSurfaceThatIsDrawn) {
    prep::SourceData d;
    d.originLatDeg = 41.60;
    d.originLonDeg = 1.82;
    d.boundsM = {-4000, -3000, 4000, 3000};
    prep::Road road;
    for (double x = -3900; x <= 3900; x += 20) // draped vertex by vertex: a vertex every 20 m
        road.line.push_back({x, 0.0});
    road.weight = 5;
    road.styleClass = 5;
    d.roads.push_back(road);
    prep::Settings s;
    s.demPath = std::string(LOAMAP_TEST_DATA_DIR) + "/dem/N41E001.hgt";
    s.terrainSpacingM = 60.0;
    auto grid = prep::readDem(s.demPath, prep::LocalFrame(d.originLatDeg, d.originLonDeg),
                              d.boundsM, s.terrainSpacingM);
    ASSERT_TRUE(grid) << grid.error().describe();
    auto built = prep::buildPackWithTerrain(d, s, {});
    ASSERT_TRUE(built) << built.error().describe();
    auto bytes = pack::serializePack(built->manifest, built->blobs);
    ASSERT_TRUE(bytes);
    auto pack = std::make_shared<const pack::PackReader>(
        *pack::PackReader::fromBytes(*bytes, "montserrat-road"));
    constexpr int W = 640, H = 480, kLevels = 12;
    tools::Headless *h = target(W, H);
    double zMean = 0.0; // the road's mean height in view
    for (double x = -600; x <= 600; x += 10)
        zMean += grid->sample(x, 0.0) / 121.0;
    const Camera cam = Camera::lookAt(glm::dvec3(0.0, -250.0, zMean), 1000.0, 90.0, 0.0);
    const glm::dmat4 vp = cam.viewProjection(double(W) / H);
    const Isovalues iso =
        isovaluesForLevels(built->manifest.terrain.minM, built->manifest.terrain.maxM, kLevels);
    // Predicted centre row per column for a road at height z(x) (NaN: not seen).
    auto predict = [&](double gamma) {
        std::vector<double> row(W, std::nan(""));
        for (double x = -3000; x <= 3000; x += 0.5) {
            const double hs = grid->sample(x, 0.0);
            const double z = (1.0 - gamma) * hs + gamma * iso.quantize(hs);
            const glm::dvec4 c = vp * glm::dvec4(x, 0.0, z, 1.0);
            const int col = int(std::floor((c.x / c.w * 0.5 + 0.5) * W));
            if (col >= 0 && col < W) row[col] = (0.5 - c.y / c.w * 0.5) * H;
        }
        return row;
    };
    auto observed = [&](const MapOptions &base) {
        MapOptions o = base;
        o.landmarks.enabled = false;
        o.style.outlineShade = 1.0f;
        for (glm::vec4 &c : o.style.roadColours)
            c = glm::vec4(1.0f, 0.0f, 1.0f, 1.0f);
        auto map = MapRenderer::create(pack, o);
        EXPECT_TRUE(map);
        (*map)->setCamera(cam);
        const auto px = test::renderRgba(*h, **map, W, H);
        std::vector<double> row(W, std::nan(""));
        for (int x = 0; x < W; ++x) {
            double sum = 0.0;
            int n = 0;
            for (int y = 0; y < H; ++y) {
                const std::uint8_t *p = &px[(std::size_t(y) * W + x) * 4]; // rows top-down
                if (p[0] > 110 && p[2] > 110 && p[1] < 60) sum += y, ++n;
            }
            if (n > 0) row[x] = sum / n;
        }
        return row;
    };
    // Share of the columns where the two surfaces are >= 2 px apart at which the road is
    // within 1 px of where `surface` puts it.
    auto share = [&](const std::vector<double> &seen, const std::vector<double> &surface,
                     const std::vector<double> &other) {
        int n = 0, hit = 0;
        for (int x = 0; x < W; ++x) {
            if (std::isnan(surface[x]) || std::isnan(other[x]) ||
                std::abs(surface[x] - other[x]) < 2.0)
                continue;
            ++n;
            hit += !std::isnan(seen[x]) && std::abs(seen[x] - surface[x]) <= 1.0;
        }
        EXPECT_GT(n, W / 10) << "too few columns tell the surfaces apart";
        return n ? double(hit) / n : 0.0;
    };
    const auto smooth = predict(0.0);
    for (const double gamma : {1.0, 0.5}) {
        SCOPED_TRACE(gamma);
        MapOptions o = stepped(kLevels, TerrainStyle::Tinted);
        o.terrain.gamma = gamma;
        const auto steps = predict(gamma);
        const auto painted = observed(o);
        EXPECT_GT(share(painted, steps, smooth), 0.8) << "the road is not on the steps";
        o.terrain.drape = false; // the control: geometry draped on the smooth surface
        const auto cut = observed(o);
        EXPECT_LT(share(cut, steps, smooth), 0.3);
        EXPECT_GT(share(cut, smooth, steps), 0.5); // where the treads do not hide it
    }
}

// The drape texture of stepped terrain is drawn again only when what it shows may change: a
// frame with the same camera, tiles and options reuses it (the same picture), a moved camera
// or a new option draws it anew.
TEST_F(TerrainGLTest, TheDrapeIsReusedWhileNothingItShowsChanges) {
    constexpr int W = 320, H = 240;
    tools::Headless *h = target(W, H);
    MapOptions o;
    o.terrain.mode = TerrainMode::Stepped;
    o.labels.enabled = false;
    o.landmarks.enabled = false; // nothing easing in: the view settles at once
    auto map = MapRenderer::create(test::monacoWithTerrain(), o);
    ASSERT_TRUE(map);
    (*map)->setCamera(Camera::lookAt(glm::dvec3(0.0), 1500.0, 40.0, 20.0));
    (void)test::renderRgba(*h, **map, W, H);
    int frames = 0;
    for (; frames < 200 && !(*map)->render(W, H).settled; ++frames) { // the landmarks come to rest
    }
    EXPECT_LT(frames, 200) << "the view never settled";
    const auto first = test::renderRgba(*h, **map, W, H);
    const std::uint64_t drawn = inspect(**map).drapeRenders();
    EXPECT_GE(drawn, 1u);
    const auto again = test::renderRgba(*h, **map, W, H);
    EXPECT_EQ(inspect(**map).drapeRenders(), drawn) << "a still frame drew the drape again";
    EXPECT_EQ(again, first);
    (*map)->setCamera(Camera::lookAt(glm::dvec3(0.0), 1500.0, 40.0, 25.0));
    (void)test::renderRgba(*h, **map, W, H);
    EXPECT_GT(inspect(**map).drapeRenders(), drawn);
    const std::uint64_t moved = inspect(**map).drapeRenders();
    o.style.kindColours[4] = glm::vec4(1.0f, 0.0f, 1.0f, 1.0f); // water in magenta
    ASSERT_TRUE((*map)->setOptions(o));
    const auto magenta = test::renderRgba(*h, **map, W, H);
    EXPECT_GT(inspect(**map).drapeRenders(), moved);
    EXPECT_NE(magenta, first);
}
