// SPDX-License-Identifier: MIT
// Non-linear views on the GPU: GLSL agrees with C++, bird's-eye rows, pedestrian foreshortening,
// culling and picking with bent bounds.
#include "RenderHarness.h"
#include "TestPacks.h"
#include "gl/Draw.h"
#include "gl/Feedback.h"
#include "gl/Interface.h"
#include "gl/Objects.h"
#include "io/OsmReader.h"
#include "loa/LoaSelection.h"
#include "render/FrameUniforms.h"

#include <loamap/MapRenderer.h>
#include <loamap/shaders/bend_probe.h>
#include <loamap/shaders/loa_probe.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <set>

using namespace loamap;
using loamap::testing::inspect;

class NonLinearViewGLTest : public test::GlTest {};
using test::idAt;
using test::kInf;

namespace {

struct Extent {
    int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1, pixels = 0;
    int width() const { return x1 - x0 + 1; }
    int height() const { return y1 - y0 + 1; }
};

Extent extentOf(const std::vector<std::uint8_t> &ids, int w, int h, std::uint32_t id) {
    Extent e;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (idAt(ids, w, x, y) == id) {
                e.x0 = std::min(e.x0, x), e.x1 = std::max(e.x1, x), e.y0 = std::min(e.y0, y),
                e.y1 = std::max(e.y1, y);
                ++e.pixels;
            }
    return e;
}

// A tall tagged tower 1 km north of the origin, an 80 m flat square (water) about 1 km north
// at x = 350, and a small building at the origin; every item in its own tile, so culling is
// per item.
std::shared_ptr<const pack::PackReader> viewPack() {
    prep::SourceData d;
    d.boundsM = {-400, -600, 400, 1400};
    prep::Building tower = test::rectBuilding(1, -10, 990, 10, 1010, 80);
    tower.taggedLandmark = true;
    tower.tagClass = 2;
    d.buildings = {tower, test::rectBuilding(2, -5, -5, 5, 5, 10)};
    prep::Area water;
    water.osmId = 3;
    water.cls = prep::AreaClass::Water;
    water.polygon.outer = {{310, 950}, {390, 950}, {390, 1030}, {310, 1030}};
    d.boundsM[2] = 500;
    d.boundsM[3] = 1100; // the square and the tower are the far end of the data
    d.areas.push_back(water);
    prep::Settings s;
    s.maxTileTriangles = 1;
    return test::packFrom(d, s);
}

std::uint32_t featureOfKind(const pack::Manifest &m, pack::FeatureKind k) {
    for (const auto &f : m.features)
        if (f.kind == k) return f.id;
    return 0;
}

MapOptions baseOptions(ViewMode view) {
    MapOptions o;
    o.view.mode = view;
    o.view.transitionSeconds = 0.0;
    o.loa.rangeOverrides = {{0, 0, kInf, kInf}, {kInf, kInf, kInf, kInf}};
    return o;
}

} // namespace

TEST_F(NonLinearViewGLTest, GlslBendAgreesWithCpp) {
    target(8, 8);
    auto prog = gl::Program::build(shaders::bend_probe::kName, shaders::bend_probe::kVertex,
                                   shaders::bend_probe::kFragment, {"v_bent", "v_bentNormal"});
    ASSERT_TRUE(prog) << prog.error().describe();
    for (ViewMode mode : {ViewMode::BirdsEye, ViewMode::Pedestrian}) {
        // Each view at its use: bird's-eye looking down, pedestrian from a low camera.
        const double pitch = mode == ViewMode::BirdsEye ? 45.0 : 25.0;
        const Camera cam = Camera::lookAt(glm::dvec3(30.0, 40.0, 0.0), 600.0, pitch, 35.0);
        const Bend b = bendFor(cam, mode);
        std::mt19937 rng(3);
        std::uniform_real_distribution<float> xy(-1500.0f, 1500.0f), z(0.0f, 120.0f);
        std::vector<float> in; // position, normal
        const int n = 2000;
        for (int i = 0; i < n; ++i) {
            const glm::vec3 nrm =
                glm::normalize(glm::vec3(xy(rng), xy(rng), std::abs(xy(rng)) + 1.0f));
            for (float v : {xy(rng), xy(rng), z(rng), nrm.x, nrm.y, nrm.z})
                in.push_back(v);
        }
        gl::Buffer src(GL_ARRAY_BUFFER);
        gl::VertexArray vao;
        src.setData(in.data(), in.size() * sizeof(float));
        vao.attribute(src, gl::kAttrPosition, 3, GL_FLOAT, false, 24, 0);
        vao.attribute(src, gl::kAttrNormal, 3, GL_FLOAT, false, 24, 12);
        ASSERT_TRUE(gl::UniformBlocks::attach(*prog));
        gl::UniformBlocks blocks;
        blocks.setBend(bendBlock(b));
        blocks.bind();
        const std::vector<float> got = gl::captureFeedback(*prog, vao, n, 6);
        ASSERT_EQ(got.size(), std::size_t(n) * 6);
        double worst = 0.0, worstNormal = 0.0;
        int bent = 0;
        for (int i = 0; i < n; ++i) {
            const glm::dvec3 p(in[i * 6], in[i * 6 + 1], in[i * 6 + 2]);
            const glm::dvec3 want = bendPoint(b, p);
            const glm::dvec3 wantN =
                bendNormal(b, p, glm::dvec3(in[i * 6 + 3], in[i * 6 + 4], in[i * 6 + 5]));
            worst = std::max(
                worst, glm::distance(want, glm::dvec3(got[i * 6], got[i * 6 + 1], got[i * 6 + 2])));
            worstNormal = std::max(
                worstNormal,
                glm::distance(wantN, glm::dvec3(got[i * 6 + 3], got[i * 6 + 4], got[i * 6 + 5])));
            bent += glm::distance(want, p) > 1.0 ? 1 : 0;
        }
        EXPECT_GT(bent, n / 4);
        // 1e-4 m is the bar; float32 at 1.5 km resolves 1.2e-4 m, so points this far
        // need a little more: the bound is 1e-4 m plus two float ulps of the coordinates.
        EXPECT_LT(worst, 1e-4 + 2.0 * 1500.0 * 1.2e-7)
            << (mode == ViewMode::BirdsEye ? "bird's-eye" : "pedestrian");
        EXPECT_LT(worstNormal, 1e-5);
    }
}

TEST_F(NonLinearViewGLTest, BirdsEyeShowsTheFarTowerWhereTheMathSaysAndPicksIt) {
    constexpr int W = 320, H = 240;
    target(W, H);
    auto pack = viewPack();
    const std::uint32_t towerId = pack->manifest().landmarks.at(0).featureId;
    MapOptions o = baseOptions(ViewMode::BirdsEye);
    auto map = MapRenderer::create(pack, o);
    ASSERT_TRUE(map);
    const Camera cam = Camera::lookAt(glm::dvec3(0.0, 0.0, 0.0), 500.0, 50.0, 0.0);
    (*map)->setCamera(cam);
    const auto ids = inspect(**map).renderIds(W, H);
    const Extent e = extentOf(ids, W, H, towerId);
    ASSERT_GT(e.pixels, 20) << "the bent far tower must be visible";
    // Prediction: the tower's top corners, enhanced as the renderer did, then bent.
    const Bend b = inspect(**map).currentBend();
    ASSERT_TRUE(b.active());
    float s = 1.0f;
    glm::vec2 off(0.0f), c0(0.0f, 1000.0f);
    for (const auto &l : inspect(**map).activeLandmarks())
        if (l.featureId == towerId) s = l.scale, off = l.offsetM, c0 = l.centreEnu;
    double top = 1e9;
    for (double dx : {-10.0, 10.0})
        for (double dy : {-10.0, 10.0}) {
            const glm::dvec3 corner(c0.x + off.x + s * dx, c0.y + off.y + s * dy, 80.0 * s);
            top = std::min(top, cam.projectToPixel(bendPoint(b, corner), W, H).y);
        }
    EXPECT_NEAR(e.y0, std::ceil(top - 0.5), 2.0);
    // In the upper part of the screen, as a skyline.
    EXPECT_LT(e.y0, H / 2);
    // Picking at the middle of what is drawn returns the tower.
    EXPECT_EQ((*map)->pick((e.x0 + e.x1) / 2, (e.y0 + e.y1) / 2, W, H), towerId);
}

TEST_F(NonLinearViewGLTest, BentGeometryIsNotCulledAndPerspectiveDoesNotShowIt) {
    constexpr int W = 320, H = 240;
    target(W, H);
    auto pack = viewPack();
    const std::uint32_t towerId = pack->manifest().landmarks.at(0).featureId;
    // Pitch 40: the top edge of the view looks 17.5 degrees down; the tower top, 1 km ahead,
    // is only ~11 degrees down, so in perspective it is above the picture (its tile culled).
    const Camera cam = Camera::lookAt(glm::dvec3(0.0), 500.0, 40.0, 0.0);
    auto persp = MapRenderer::create(pack, baseOptions(ViewMode::Perspective));
    ASSERT_TRUE(persp);
    (*persp)->setCamera(cam);
    EXPECT_EQ(extentOf(inspect(**persp).renderIds(W, H), W, H, towerId).pixels, 0)
        << "above the top edge in perspective";
    auto bird = MapRenderer::create(pack, baseOptions(ViewMode::BirdsEye));
    ASSERT_TRUE(bird);
    (*bird)->setCamera(cam);
    EXPECT_GT(extentOf(inspect(**bird).renderIds(W, H), W, H, towerId).pixels, 50)
        << "bent into view, so not culled";
}

TEST_F(NonLinearViewGLTest, PedestrianShowsTheFarAreaFromAbove) {
    constexpr int W = 320, H = 240;
    target(W, H);
    auto pack = viewPack();
    const std::uint32_t waterId = featureOfKind(pack->manifest(), pack::FeatureKind::Water);
    // Low, nearly horizontal view: the far square is a thin sliver in perspective.
    const Camera cam = Camera::lookAt(glm::dvec3(350.0, 700.0, 0.0), 250.0, 10.0, 0.0);
    double ratio[2] = {0, 0};
    int i = 0;
    for (ViewMode mode : {ViewMode::Perspective, ViewMode::Pedestrian}) {
        MapOptions o = baseOptions(mode);
        auto map = MapRenderer::create(pack, o);
        ASSERT_TRUE(map);
        (*map)->setCamera(cam);
        const Extent e = extentOf(inspect(**map).renderIds(W, H), W, H, waterId);
        ASSERT_GT(e.pixels, 10);
        ratio[i++] = double(e.height()) / e.width();
    }
    // A square seen from above has height/width ~1 on screen. In perspective it lies ~500 m
    // ahead of an eye 43 m up: ~0.08. Pedestrian's arc spans the data ahead (to y = 1100) and
    // tilts the square, near its far end, towards the camera (about 50 degrees): ~0.6.
    EXPECT_LT(ratio[0], 0.2);
    EXPECT_GT(ratio[1], 0.5);
    EXPECT_GT(ratio[1], 5.0 * ratio[0]);
}

TEST_F(NonLinearViewGLTest, SwitchingModesAnimates) {
    target(16, 16);
    MapOptions o = baseOptions(ViewMode::Perspective);
    o.view.transitionSeconds = 10.0; // long: the test samples the start of the animation
    auto map = MapRenderer::create(viewPack(), o);
    ASSERT_TRUE(map);
    (*map)->setCamera(Camera::lookAt(glm::dvec3(0.0), 500.0, 30.0, 0.0));
    EXPECT_FALSE(inspect(**map).currentBend().active());
    o.view.mode = ViewMode::BirdsEye;
    ASSERT_TRUE((*map)->setOptions(o));
    const double target = bendFor((*map)->camera(), ViewMode::BirdsEye).angleRad;
    const double now = inspect(**map).currentBend().angleRad;
    EXPECT_LT(now, 0.05 * target) << "a mode switch must not jump";
}

// The GLSL LOA contribution of single LOAs and of LOA spans (chunks/loa_transition.glsl)
// equals the C++ one, through the LOA
// uniform block, on random distances around every edge of several ranges.
TEST_F(NonLinearViewGLTest, GlslLoaContributionAgreesWithCpp) {
    target(8, 8);
    auto prog = gl::Program::build(shaders::loa_probe::kName, shaders::loa_probe::kVertex,
                                   shaders::loa_probe::kFragment, {"v_contribution"});
    ASSERT_TRUE(prog) << prog.error().describe();
    ASSERT_TRUE(gl::UniformBlocks::attach(*prog));
    const std::vector<loa::Range> ranges = {{0, 0, 600, 900},
                                            {600, 900, 1800, 2500},
                                            {1800, 2500, 5000, 8000},
                                            {100, 100, 100, 100},
                                            {0, 0, kInf, kInf}};
    gl::LoaBlock block{};
    for (std::size_t k = 0; k < ranges.size(); ++k)
        std::copy(ranges[k].begin(), ranges[k].end(), block.range[k]);
    block.count = int(ranges.size());
    gl::UniformBlocks blocks;
    blocks.setLoa(block);
    blocks.bind();
    std::mt19937 rng(7);
    std::vector<float> in;
    for (std::size_t k = 0; k < ranges.size(); ++k)
        for (float edge : ranges[k]) {
            if (std::isinf(edge)) edge = 1e6f;
            std::uniform_real_distribution<float> near(std::max(0.0f, edge - 200.0f),
                                                       edge + 200.0f);
            for (int i = 0; i < 100; ++i) {
                in.insert(in.end(), {near(rng), float(k), float(k)});
                const float last = float(std::min(k + 1 + std::size_t(i % 3), ranges.size() - 1));
                in.insert(in.end(), {near(rng), float(k), last}); // shared features (spans)
            }
        }
    const int n = int(in.size() / 3);
    gl::Buffer src(GL_ARRAY_BUFFER);
    gl::VertexArray vao;
    src.setData(in.data(), in.size() * sizeof(float));
    vao.attribute(src, gl::kAttrPosition, 3, GL_FLOAT, false, 12, 0);
    const std::vector<float> got = gl::captureFeedback(*prog, vao, n, 1);
    ASSERT_EQ(got.size(), std::size_t(n));
    double worst = 0.0;
    int partial = 0;
    for (int i = 0; i < n; ++i) {
        const float *p = &in[std::size_t(i) * 3];
        const float want =
            loa::spanContribution(ranges, std::uint32_t(p[1]), std::uint32_t(p[2]), p[0]);
        worst = std::max(worst, double(std::abs(want - got[std::size_t(i)])));
        partial += want > 0.0f && want < 1.0f ? 1 : 0;
    }
    EXPECT_GT(partial, n / 10); // the samples reach into the blend zones
    EXPECT_LT(worst, 1e-5);     // float division on both sides
}

namespace {

// Distinct feature ids in an id buffer, and whether the top tenth of rows holds both sky
// (id 0) and a building, block or landmark.
struct ViewCensus {
    std::size_t features = 0;
    bool topSky = false, topCity = false;
};

ViewCensus census(const pack::Manifest &m, const std::vector<std::uint8_t> &ids, int w, int h) {
    std::set<std::uint32_t> seen;
    ViewCensus c;
    auto solid = [&](std::uint32_t id) {
        const pack::Feature *it = pack::findFeature(m, id);
        return it &&
               (it->kind == pack::FeatureKind::Building || it->kind == pack::FeatureKind::Block ||
                it->kind == pack::FeatureKind::Landmark);
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::uint32_t id = idAt(ids, w, x, y);
            if (id) seen.insert(id);
            if (y < h / 10) {
                c.topSky = c.topSky || id == 0;
                c.topCity = c.topCity || (id && solid(id));
            }
        }
    c.features = seen.size();
    return c;
}

ViewCensus censusOf(ViewMode mode, const Camera &cam, int w, int h) {
    MapOptions o;
    o.view.mode = mode;
    o.view.transitionSeconds = 0.0;
    auto map = MapRenderer::create(test::monaco(), o);
    EXPECT_TRUE(map);
    (*map)->setCamera(cam);
    return census(test::monaco()->manifest(), inspect(**map).renderIds(w, h), w, h);
}

} // namespace

// The bent view's census from `cam`, checked to show >= 1.2x the features of perspective.
ViewCensus showsMoreThanPerspective(ViewMode mode, const Camera &cam) {
    constexpr int W = 320, H = 240;
    const ViewCensus flat = censusOf(ViewMode::Perspective, cam, W, H);
    const ViewCensus bent = censusOf(mode, cam, W, H);
    EXPECT_GE(double(bent.features), 1.2 * double(flat.features))
        << bent.features << " vs " << flat.features << " features in perspective";
    return bent;
}

TEST_F(NonLinearViewGLTest, BirdsEyeFromAboveShowsTheFarCitysSilhouette) {
    // Thesis Fig. 4.14: a 2D-like view below, the city's silhouette against the sky above.
    target(320, 240);
    const ViewCensus bird = showsMoreThanPerspective(
        ViewMode::BirdsEye, Camera::lookAt(glm::dvec3(0.0), 400.0, 85.0, 20.0));
    EXPECT_TRUE(bird.topSky) << "no sky in the top rows";
    EXPECT_TRUE(bird.topCity) << "no building silhouette in the top rows";
}

namespace {

// An old town of irregular streets: a 70 m grid of junctions each moved up to 22 m, streets
// between neighbours, and in every block four houses of 8-14 m about its centre, 2 x 2 km.
prep::SourceData irregularTown() {
    prep::SourceData d;
    d.boundsM = {0, 0, 2000, 2000};
    constexpr int n = 28;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jitter(-22.0, 22.0), size(9.0, 15.0), h(8.0, 14.0);
    std::vector<glm::dvec2> node(std::size_t(n * n));
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            node[std::size_t(i * n + j)] =
                glm::dvec2(55.0 + 70.0 * i + jitter(rng), 55.0 + 70.0 * j + jitter(rng));
    const auto at = [&](int i, int j) { return node[std::size_t(i * n + j)]; };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (const auto &[di, dj] : {std::pair{1, 0}, {0, 1}}) {
                if (i + di >= n || j + dj >= n) continue;
                prep::Road r;
                r.line = {at(i, j), at(i + di, j + dj)};
                r.weight = (i % 6 == 0 && di == 0) || (j % 6 == 0 && dj == 0) ? 2 : 1;
                r.styleClass = std::uint8_t(r.weight);
                d.roads.push_back(r);
            }
    std::int64_t id = 1;
    for (int i = 0; i + 1 < n; ++i)
        for (int j = 0; j + 1 < n; ++j) {
            const glm::dvec2 c = 0.25 * (at(i, j) + at(i + 1, j) + at(i, j + 1) + at(i + 1, j + 1));
            for (const auto &[dx, dy] : {std::pair{-1, -1}, {1, -1}, {-1, 1}, {1, 1}}) {
                const double w = size(rng), l = size(rng);
                const glm::dvec2 q = c + glm::dvec2(dx * 10.0, dy * 10.0);
                d.buildings.push_back(test::rectBuilding(id++, q.x - 0.5 * w, q.y - 0.5 * l,
                                                         q.x + 0.5 * w, q.y + 0.5 * l, h(rng)));
            }
        }
    return d;
}

} // namespace

// Pedestrian from a low camera (pitch 8, 300 m) shows the far city from above: from the
// centre of the sample, of Helsinki (© OpenStreetMap contributors, ODbL) and of an irregular
// synthetic old town, looking four ways, never fewer distinct features than perspective and
// at least 1.2x as many on the mean (towards the sea there is less to show). The bend comes
// from the data's box and the camera (bendFor): its arc spans the data ahead.
TEST_F(NonLinearViewGLTest, PedestrianFromALowCameraShowsTheFarCityFromAbove) {
    constexpr int W = 320, H = 240;
    target(W, H);
    auto helsinki = prep::readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/Helsinki.osm.pbf", {});
    ASSERT_TRUE(helsinki);
    const std::pair<const char *, std::shared_ptr<const pack::PackReader>> cities[] = {
        {"sample", test::monaco()},
        {"Helsinki", test::packFrom(std::move(*helsinki))},
        {"irregular town", test::packFrom(irregularTown())}};
    for (const auto &[name, pack] : cities) {
        ASSERT_TRUE(pack) << name;
        const auto &b = pack->manifest().origin.boundsM;
        const glm::dvec3 centre(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), 0.0);
        double ratio = 0.0;
        for (const double heading : {20.0, 110.0, 200.0, 290.0}) {
            SCOPED_TRACE(std::string(name) + ", heading " + std::to_string(int(heading)));
            const Camera cam = Camera::lookAt(centre, 300.0, 8.0, heading);
            const auto count = [&](ViewMode mode) {
                MapOptions o;
                o.view.mode = mode;
                o.view.transitionSeconds = 0.0;
                auto map = MapRenderer::create(pack, o);
                EXPECT_TRUE(map);
                (*map)->setCamera(cam);
                return census(pack->manifest(), inspect(**map).renderIds(W, H), W, H).features;
            };
            const std::size_t flat = count(ViewMode::Perspective),
                              bent = count(ViewMode::Pedestrian);
            EXPECT_GE(bent, flat) << "never fewer";
            ratio += double(bent) / double(flat) / 4.0;
        }
        EXPECT_GE(ratio, 1.2) << name << ": the mean over the four headings";
    }
}

// No ghost town: the far city a bend lifts into view shows one LOA (bentSnap), so in a frame
// that is not snapped (any single loamap-render picture) the buildings and blocks of the
// bent-up top of the screen are those of the snapped frame, not half-transparent buildings
// over their blocks (without bentSnap over half of their pixels differ).
TEST_F(NonLinearViewGLTest, TheBentFarCityShowsOneLoaNotACrossFade) {
    constexpr int W = 320, H = 240;
    tools::Headless *h = target(W, H);
    const Camera cam = Camera::lookAt(glm::dvec3(0.0), 300.0, 8.0, 20.0);
    const Bend bend = bendFor(cam, ViewMode::Pedestrian, test::monaco()->manifest().origin.boundsM);
    const float arc = float(bend.radiusM * bend.angleRad), s0 = float(bend.s0M);
    std::vector<std::uint8_t> px[2], ids;
    for (int k = 0; k < 2; ++k) {
        MapOptions o;
        o.view.mode = ViewMode::Pedestrian;
        o.view.transitionSeconds = 0.0;
        o.labels.enabled = false;
        o.landmarks.enabled = false;
        o.loa.snap = k == 1;
        o.style.kindColours[0] = glm::vec4(0.9f, 0.1f, 0.1f, 1.0f); // buildings red,
        o.style.kindColours[1] = glm::vec4(0.1f, 0.1f, 0.9f, 1.0f); // blocks blue
        // The buildings fade into the blocks over the second half of the arc.
        const float a = s0 + 0.55f * arc, b = s0 + 0.85f * arc;
        o.loa.rangeOverrides = {{0, 0, a, b}, {a, b, kInf, kInf}};
        for (std::size_t l = 2; l < test::monaco()->manifest().loas.size(); ++l)
            o.loa.rangeOverrides.push_back({kInf, kInf, kInf, kInf});
        auto map = MapRenderer::create(test::monaco(), o);
        ASSERT_TRUE(map);
        (*map)->setCamera(cam);
        px[k] = test::renderRgba(*h, **map, W, H);
        if (k == 1) ids = inspect(**map).renderIds(W, H);
    }
    // The screen row where the ground has turned half of the arc (the bent ground snaps fully
    // from a quarter on; what stands on the ground before it reaches up to here).
    const glm::dvec3 half =
        bend.originEnu + (bend.s0M + 0.5 * bend.radiusM * bend.angleRad) * bend.forwardEnu;
    const int row = int(cam.projectToPixel(bendPoint(bend, half), W, H).y);
    ASSERT_GT(row, H / 8) << "the bent part fills the top of the view";
    // Buildings and blocks (a long road or area fades by its centre, which may lie before the
    // bend).
    const pack::Manifest &m = test::monaco()->manifest();
    const auto standing = [&](int x, int y) {
        const pack::Feature *f = pack::findFeature(m, idAt(ids, W, x, y));
        return f && (f->kind == pack::FeatureKind::Building || f->kind == pack::FeatureKind::Block);
    };
    int differ = 0, n = 0;
    for (int y = 0; y < row - 2; ++y)
        for (int x = 0; x < W; ++x) {
            if (!standing(x, y)) continue;
            ++n;
            const std::size_t i = (std::size_t(y) * W + std::size_t(x)) * 4;
            int most = 0;
            for (int c = 0; c < 3; ++c)
                most = std::max(most, std::abs(int(px[0][i + std::size_t(c)]) -
                                               int(px[1][i + std::size_t(c)])));
            differ += most > 8;
        }
    ASSERT_GT(n, 300);
    EXPECT_LT(differ, n / 100) << differ << " of " << n << " pixels of the bent part differ";
}

TEST_F(NonLinearViewGLTest, BentViewsHaveASkyAndFogPerspectiveKeepsItsBackground) {
    constexpr int W = 240, H = 180;
    tools::Headless *h = target(W, H);
    auto render = [&](ViewMode mode, const Camera &cam, float fog) {
        MapOptions o;
        o.view.mode = mode;
        o.view.transitionSeconds = 0.0;
        o.landmarks.enabled = false;
        o.style.fogDistanceFactor = fog;
        auto map = MapRenderer::create(test::monaco(), o);
        EXPECT_TRUE(map);
        (*map)->setCamera(cam);
        h->context.bindTarget();
        inspect(**map).renderComplete(W, H);
        return std::make_pair(h->context.readRgba(), inspect(**map).renderIds(W, H));
    };
    const MapStyle style;
    auto isClear = [&](const std::uint8_t *p) {
        return std::abs(p[0] - style.clearColor.r * 255.0f) < 2.0f &&
               std::abs(p[2] - style.clearColor.b * 255.0f) < 2.0f;
    };
    // From above: the bird's-eye top row shows sky (blue above the horizon colour) wherever no
    // feature stands; perspective shows the map's background there.
    const Camera above = Camera::lookAt(glm::dvec3(0.0), 400.0, 85.0, 20.0);
    for (ViewMode mode : {ViewMode::BirdsEye, ViewMode::Perspective}) {
        const auto [px, ids] = render(mode, above, 1.5f);
        int sky = 0, empty = 0;
        for (int x = 0; x < W; ++x) {
            if (idAt(ids, W, x, 0) != 0) continue;
            ++empty;
            const std::uint8_t *p = &px[std::size_t(x) * 4];
            sky += !isClear(p) && p[2] > p[0] + 20 ? 1 : 0;
        }
        if (mode == ViewMode::BirdsEye) {
            EXPECT_GT(empty, W / 4) << "no sky pixels in the top row";
            EXPECT_EQ(sky, empty) << "the bird's-eye top row is not sky";
        } else {
            EXPECT_EQ(sky, 0) << "perspective got a sky";
        }
    }
    // Fog: in the bird's-eye from 900 m the far city (upper rows) fades towards the horizon
    // colour while the near rows keep their colours.
    const Camera mid = Camera::lookAt(glm::dvec3(0.0), 900.0, 35.0, 20.0);
    const auto withFog = render(ViewMode::BirdsEye, mid, 1.5f).first;
    const auto noFog = render(ViewMode::BirdsEye, mid, 0.0f).first;
    auto rowsDiff = [&](int y0, int y1) {
        double sum = 0.0;
        for (int y = y0; y < y1; ++y)
            for (int x = 0; x < W * 4; ++x)
                sum += std::abs(int(withFog[std::size_t(y) * W * 4 + x]) -
                                int(noFog[std::size_t(y) * W * 4 + x]));
        return sum / double((y1 - y0) * W * 4);
    };
    const double nearRows = rowsDiff(H * 3 / 4, H), farRows = rowsDiff(H / 4, H / 2);
    EXPECT_LT(nearRows, 2.0) << "fog on the near city";
    EXPECT_GT(farRows, 2.0 * nearRows + 0.5) << "no fog on the far city";
}
