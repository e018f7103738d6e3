// SPDX-License-Identifier: MIT
// Landmark enhancement on the GPU: projected size, squeeze, frame-to-frame stability.
#include "RenderHarness.h"
#include "TestPacks.h"

#include <loamap/MapRenderer.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

using namespace loamap;
using loamap::testing::inspect;

class LandmarkGLTest : public test::GlTest {};
using test::idAt;
using test::kInf;

namespace {

// A 400 m square with a tagged 20 m, 40 m tall tower (id 1) in the middle: a landmark.
prep::SourceData towerInTheMiddle() {
    prep::SourceData d;
    d.boundsM = {0, 0, 400, 400};
    prep::Building tower = test::rectBuilding(1, 190, 190, 210, 210, 40);
    tower.taggedLandmark = true;
    tower.tagClass = 1;
    d.buildings.push_back(tower);
    return d;
}

// Rows in column x showing `id`.
int rowsOf(const std::vector<std::uint8_t> &ids, int w, int h, int x, std::uint32_t id) {
    int n = 0;
    for (int y = 0; y < h; ++y)
        n += idAt(ids, w, x, y) == id ? 1 : 0;
    return n;
}

// Rows of the id buffer showing `id` anywhere: the projected height of a feature.
int rowsWith(const std::vector<std::uint8_t> &ids, int w, int h, std::uint32_t id) {
    int n = 0;
    for (int y = 0; y < h; ++y) {
        bool hit = false;
        for (int x = 0; x < w && !hit; ++x)
            hit = idAt(ids, w, x, y) == id;
        n += hit ? 1 : 0;
    }
    return n;
}

} // namespace

TEST_F(LandmarkGLTest, TallestRealLandmarkKeepsItsSizeOverItsWholeInterval) {
    // The sample's tallest landmark with the pack's own LOA ranges: drawn and scaled at 20 %
    // and 60 % of its interval, whatever LOA is current there (it used to vanish with LOA
    // level + 1, long before d_end), and shrinking as 1/d without enhancement.
    const auto &pack = test::monaco();
    const pack::Manifest &m = pack->manifest();
    const pack::Landmark *tallest = nullptr;
    for (const pack::Landmark &l : m.landmarks) {
        // Every landmark is stored for the LOAs until its d_end plus the widest end blend.
        const std::uint8_t last = m.features[l.featureId - m.features.front().id].lastLoa;
        if (last + 1u < m.loas.size()) {
            EXPECT_GE(m.loas[last].rangeM[2], l.dEndM + 0.5f * (l.dEndM - l.dStartM))
                << "landmark " << l.featureId;
        }
        if (std::isfinite(l.dEndM) && (!tallest || l.heightM > tallest->heightM)) tallest = &l;
    }
    ASSERT_NE(tallest, nullptr);
    const double span = tallest->dEndM - tallest->dStartM;
    const double d1 = tallest->dStartM + 0.2 * span, d2 = tallest->dStartM + 0.6 * span;
    // Look from the landmark towards the others, so that no other scaled landmark stands
    // between it and the camera.
    glm::dvec2 others(0.0);
    for (const pack::Landmark &l : m.landmarks)
        others += glm::dvec2(l.centroidM[0], l.centroidM[1]) / double(m.landmarks.size());
    const glm::dvec2 toOthers = others - glm::dvec2(tallest->centroidM[0], tallest->centroidM[1]);
    const double heading = glm::degrees(std::atan2(toOthers.x, toOthers.y));
    constexpr int W = 400, H = 2000;
    target(W, H);
    auto rowsAt = [&](bool enhance, double dist) {
        MapOptions o;
        o.landmarks.enabled = enhance;
        o.landmarks.cages = false; // the thesis' scale law alone (a cage may hold it smaller)
        auto map = MapRenderer::create(pack, o);
        EXPECT_TRUE(map);
        const glm::dvec3 at(tallest->centroidM[0], tallest->centroidM[1], 0.0);
        (*map)->setCamera(Camera::lookAt(at, dist, 20.0, heading));
        for (int i = 0; i < 30; ++i) // the displacement settles
            (*map)->render(W, H);
        return rowsWith(inspect(**map).renderIds(W, H), W, H, tallest->featureId);
    };
    SCOPED_TRACE("landmark " + std::to_string(tallest->featureId) + ", " +
                 std::to_string(tallest->heightM) + " m, d " + std::to_string(d1) + " / " +
                 std::to_string(d2) + " m");
    const int near = rowsAt(true, d1), far = rowsAt(true, d2);
    ASSERT_GT(near, 40) << "the landmark is not on screen at its legible size: " << near;
    EXPECT_NEAR(far, near, 0.05 * near) << "constant projected height over the interval";
    // Without enhancement: 1/d between d_start and the first test distance (at 60 % it is
    // below a pixel wide).
    const int startOff = rowsAt(false, tallest->dStartM), nearOff = rowsAt(false, d1);
    const double expected = tallest->dStartM / d1;
    ASSERT_GT(nearOff, 0) << "without enhancement it is still drawn, only smaller";
    EXPECT_NEAR(double(nearOff) / startOff, expected, 0.1 * expected + 1.0 / startOff);
}

TEST_F(LandmarkGLTest, ProjectedHeightStaysConstantWhileAnOrdinaryBuildingShrinks) {
    // 40 m tower (tagged: a landmark) and an identical ordinary building 1 km east.
    prep::SourceData d;
    d.boundsM = {0, 0, 2000, 1000};
    prep::Building tower = test::rectBuilding(1, 495, 495, 505, 505, 40);
    tower.taggedLandmark = true;
    tower.tagClass = 1; // district: d_end 5 km
    d.buildings = {tower, test::rectBuilding(2, 1495, 495, 1505, 505, 40)};
    auto pack = test::packFrom(d);
    const auto &m = pack->manifest();
    ASSERT_EQ(m.landmarks.size(), 1u);
    const pack::Landmark &lm = m.landmarks[0];
    // d_start: 40 m is 48 px on a 1080 px, 45 deg view at 40*1080/(2 tan(22.5) 48) m.
    EXPECT_NEAR(lm.dStartM, 40.0 * 1080.0 / (2.0 * std::tan(glm::radians(22.5)) * 48.0), 0.5);
    EXPECT_EQ(lm.dEndM, 5000.0f);
    std::uint32_t ordinaryId = 0;
    for (const auto &f : m.features)
        if (f.kind == pack::FeatureKind::Building) ordinaryId = f.id;
    ASSERT_NE(ordinaryId, 0u);

    // A tall, narrow view: 2000 px high makes the landmark ~89 px, so 3 % is ~2.7 px.
    constexpr int W = 48, H = 2000;
    target(W, H);
    MapOptions o;
    o.loa.rangeOverrides = {{0, 0, kInf, kInf},
                            {kInf, kInf, kInf, kInf}}; // buildings at every distance
    o.landmarks.maxScale = 10.0f;
    auto map = MapRenderer::create(pack, o);
    ASSERT_TRUE(map);
    const float eps = 0.1f * (lm.dEndM - lm.dStartM);
    std::vector<double> distances = {lm.dStartM + eps + 50.0, 2600.0, lm.dEndM - eps - 50.0};
    std::vector<int> landmarkRows, ordinaryRows;
    for (double dist : distances) {
        (*map)->setCamera(Camera::lookAt(glm::dvec3(500.0, 500.0, 20.0), dist, 0.0, 0.0));
        landmarkRows.push_back(rowsOf(inspect(**map).renderIds(W, H), W, H, W / 2, lm.featureId));
        (*map)->setCamera(Camera::lookAt(glm::dvec3(1500.0, 500.0, 20.0), dist, 0.0, 0.0));
        ordinaryRows.push_back(rowsOf(inspect(**map).renderIds(W, H), W, H, W / 2, ordinaryId));
    }
    for (std::size_t i = 0; i < distances.size(); ++i) {
        SCOPED_TRACE(distances[i]);
        EXPECT_NEAR(landmarkRows[i], landmarkRows[0], 0.03 * landmarkRows[0]);
        // Ordinary: shrinks as 1/d (5 %: it is only ~30 px at the far end, so +-1 px of
        // rasterisation is already 3 %).
        EXPECT_NEAR(ordinaryRows[i] * distances[i], ordinaryRows[0] * distances[0],
                    0.05 * ordinaryRows[0] * distances[0]);
    }
    EXPECT_NEAR(landmarkRows[0], 48.0 * H / 1080.0, 0.05 * 48.0 * H / 1080.0); // the legible size
}

TEST_F(LandmarkGLTest, NoNeighbourCoversTheScaledFootprintAfterSqueeze) {
    // A 20 m landmark among eight thin, very tall neighbours 18 m from its centre: scaled up
    // without the squeeze, its footprint would reach under them and they would cover it.
    prep::SourceData d = towerInTheMiddle();
    std::int64_t id = 2;
    for (auto [dx, dy] : {std::pair{18.0, 0.0},
                          {-18.0, 0.0},
                          {0.0, 18.0},
                          {0.0, -18.0},
                          {13.0, 13.0},
                          {-13.0, 13.0},
                          {13.0, -13.0},
                          {-13.0, -13.0}})
        d.buildings.push_back(
            test::rectBuilding(id++, 198 + dx, 198 + dy, 202 + dx, 202 + dy, 300));
    prep::Settings s;
    s.landmarkK = 100.0; // only the tagged tower is a landmark
    auto pack = test::packFrom(d, s);
    ASSERT_EQ(pack->manifest().landmarks.size(), 1u);
    const std::uint32_t towerId = pack->manifest().landmarks[0].featureId;

    constexpr int W = 300, H = 300;
    target(W, H);
    for (bool clip : {true, false}) {
        MapOptions o;
        o.loa.rangeOverrides = {{0, 0, kInf, kInf}, {kInf, kInf, kInf, kInf}};
        o.landmarks.dStartOverrideM = 200.0f;
        o.landmarks.clipBlocks = clip;
        auto map = MapRenderer::create(pack, o);
        ASSERT_TRUE(map);
        const Camera cam = Camera::lookAt(glm::dvec3(200.0, 200.0, 0.0), 400.0, 90.0, 0.0);
        (*map)->setCamera(cam);
        const auto ids = inspect(**map).renderIds(W, H);
        ASSERT_EQ(inspect(**map).activeLandmarks().size(), 1u);
        const LandmarkState &l = inspect(**map).activeLandmarks()[0];
        EXPECT_GT(l.scale, 1.5f);
        // The scaled roof (40 s m up, half-width 10 s m about the displaced centre), shrunk by
        // 5 % so edge pixels whose coverage is a matter of rasterisation stay out.
        const glm::vec2 c = l.centreEnu + l.offsetM;
        const double half = 10.0 * l.scale * 0.95, top = 40.0 * l.scale;
        const glm::dvec3 a = cam.projectToPixel(glm::dvec3(c.x - half, c.y - half, top), W, H);
        const glm::dvec3 b = cam.projectToPixel(glm::dvec3(c.x + half, c.y + half, top), W, H);
        int inside = 0, foreign = 0;
        for (int y = int(std::ceil(std::min(a.y, b.y))); y < int(std::max(a.y, b.y)); ++y)
            for (int x = int(std::ceil(std::min(a.x, b.x))); x < int(std::max(a.x, b.x)); ++x) {
                ++inside;
                if (idAt(ids, W, x, y) != towerId) ++foreign;
            }
        EXPECT_GT(inside, 400);
        EXPECT_EQ(foreign, 0) << "clip blocks: " << clip;
    }
}

TEST_F(LandmarkGLTest, FlyingTheCameraMovesOffsetsBoundedPerFrame) {
    constexpr int W = 160, H = 120;
    tools::Headless *h = target(W, H);
    MapOptions o;
    o.landmarks.maxLandmarks = 64;
    o.landmarks.maxOffsetStep = 0.1f;
    auto map = MapRenderer::create(test::monaco(), o);
    ASSERT_TRUE(map);
    std::map<std::uint32_t, LandmarkState> previous;
    std::size_t compared = 0, displaced = 0;
    for (int frame = 0; frame < 80; ++frame) {
        // Zoom out from 300 m to 3 km while turning: scales and zones change every frame.
        const double dist = 300.0 * std::pow(10.0, frame / 79.0);
        (*map)->setCamera(
            Camera::lookAt(glm::dvec3(-200.0 + 5.0 * frame, 0.0, 0.0), dist, 50.0, 2.0 * frame));
        h->context.bindTarget();
        (*map)->render(W, H);
        std::map<std::uint32_t, LandmarkState> now;
        for (const LandmarkState &l : inspect(**map).activeLandmarks()) {
            now[l.featureId] = l;
            displaced += glm::length(l.offsetM) > 0.01f ? 1 : 0;
            auto it = previous.find(l.featureId);
            if (it == previous.end()) continue;
            ++compared;
            EXPECT_LE(glm::length(l.offsetM - it->second.offsetM),
                      o.landmarks.maxOffsetStep * l.scale * l.radiusM + 1e-3f)
                << "landmark " << l.featureId << " frame " << frame;
        }
        previous = std::move(now);
    }
    EXPECT_GT(compared, 100u);
    EXPECT_GT(displaced, 0u) << "the path should make some landmarks repel each other";
}

// Picking between frames changes no animation state: a renderer that picks after every frame
// moves its landmarks exactly as one that does not (and they do move, so this can fail).
TEST_F(LandmarkGLTest, PickingDoesNotAdvanceTheLandmarkFrame) {
    constexpr int W = 160, H = 120;
    tools::Headless *h = target(W, H);
    MapOptions o;
    o.landmarks.maxLandmarks = 64;
    o.landmarks.dStartOverrideM = 100.0f; // many enhanced landmarks: repulsion moves them
    auto picked = MapRenderer::create(test::monaco(), o);
    auto plain = MapRenderer::create(test::monaco(), o);
    ASSERT_TRUE(picked && plain);
    std::size_t moved = 0;
    std::vector<LandmarkState> before;
    for (int frame = 0; frame < 12; ++frame) {
        const Camera cam =
            Camera::lookAt(glm::dvec3(-100.0 + 10.0 * frame, 0.0, 0.0), 1500.0, 50.0, 3.0 * frame);
        for (auto *m : {&*picked, &*plain}) {
            (*m)->setCamera(cam);
            h->context.bindTarget();
            (*m)->render(W, H);
        }
        const auto afterRender = inspect(**picked).activeLandmarks();
        for (int i = 0; i < 3; ++i)
            (*picked)->pick(W / 2 + i, H / 2, W, H);
        const auto &a = inspect(**picked).activeLandmarks();
        const auto &b = inspect(**plain).activeLandmarks();
        ASSERT_EQ(a.size(), b.size()) << "frame " << frame;
        ASSERT_EQ(a.size(), afterRender.size());
        for (std::size_t k = 0; k < a.size(); ++k) {
            EXPECT_EQ(a[k].featureId, b[k].featureId);
            EXPECT_EQ(a[k].offsetM, b[k].offsetM)
                << "frame " << frame << " landmark " << a[k].featureId;
            EXPECT_EQ(a[k].offsetM, afterRender[k].offsetM) << "pick changed the shown state";
            EXPECT_EQ(a[k].scale, afterRender[k].scale) << "pick scaled from other distances";
        }
        if (before.size() == b.size())
            for (std::size_t k = 0; k < b.size(); ++k)
                moved += b[k].offsetM != before[k].offsetM ? 1 : 0;
        before = b;
    }
    EXPECT_GT(moved, 0u) << "the landmarks should repel each other, or this test cannot fail";
}

// An enlarged landmark clips the blocks in its zone and stands on their floor, not on a hole:
// inside the zone, around its roof, the ground shows the block's colour a shade darker
// (kBlockFloorShade, lit the same), where it would otherwise show the bare ground.
TEST_F(LandmarkGLTest, AClippedBlockShowsItsFloorAroundTheLandmark) {
    prep::SourceData d = towerInTheMiddle();
    std::int64_t id = 2;
    for (double x = 60; x < 340; x += 14)
        for (double y = 60; y < 340; y += 14)
            if (std::hypot(x + 5 - 200, y + 5 - 200) > 22)
                d.buildings.push_back(test::rectBuilding(id++, x, y, x + 10, y + 10, 10));
    prep::Settings s;
    s.landmarkK = 100.0; // only the tagged tower is a landmark
    auto pack = test::packFrom(d, s);
    ASSERT_EQ(pack->manifest().landmarks.size(), 1u);
    constexpr int W = 300, H = 300;
    tools::Headless *h = target(W, H);
    MapOptions o;
    o.loa.rangeOverrides = {{0, 0, 0, 0}, {0, 0, kInf, kInf}}; // the blocks only
    o.landmarks.dStartOverrideM = 200.0f;
    auto map = MapRenderer::create(pack, o);
    ASSERT_TRUE(map);
    const Camera cam = Camera::lookAt(glm::dvec3(200.0, 200.0, 0.0), 400.0, 90.0, 0.0);
    (*map)->setCamera(cam);
    const auto ids = inspect(**map).renderIds(W, H); // loads the tiles
    h->context.bindTarget();
    for (int i = 0; i < 3; ++i)
        (*map)->render(W, H);
    const std::vector<std::uint8_t> rgba = h->context.readRgba(); // rows top down
    ASSERT_EQ(inspect(**map).activeLandmarks().size(), 1u);
    const LandmarkState &l = inspect(**map).activeLandmarks()[0];
    ASSERT_GT(l.scale, 1.5f);
    const glm::dvec2 c(l.centreEnu + l.offsetM);
    const double roof = l.radiusM * l.scale, zone = o.landmarks.zeta * l.scale * l.radiusM;
    auto pixel = [&](glm::dvec2 p, double z) {
        const glm::dvec3 q = cam.projectToPixel(glm::dvec3(p, z), W, H);
        return glm::ivec2(int(q.x), int(q.y));
    };
    auto colourAt = [&](glm::ivec2 q) {
        const std::size_t i = (std::size_t(q.y) * W + std::size_t(q.x)) * 4;
        return glm::vec3(rgba[i], rgba[i + 1], rgba[i + 2]);
    };
    // The block's roof far from the zone, and the floor in the ring between roof and zone edge.
    const glm::ivec2 blockAt = pixel(glm::dvec2(330, 330), 10.0);
    ASSERT_NE(idAt(ids, W, blockAt.x, blockAt.y), 0u) << "a block far from the zone";
    const glm::vec3 block = colourAt(blockAt);
    int ring = 0, floors = 0;
    for (int a = 0; a < 36; ++a) {
        const double t = a * 10.0 * 3.14159265358979 / 180.0;
        const glm::ivec2 q =
            pixel(c + 0.5 * (roof + zone) * glm::dvec2(std::cos(t), std::sin(t)), 0.0);
        if (idAt(ids, W, q.x, q.y) != 0u) continue; // the tower itself, where it leans over
        ++ring;
        const glm::vec3 got = colourAt(q), want = block * 0.88f;
        floors += std::abs(got.r - want.r) <= 8 && std::abs(got.g - want.g) <= 8 &&
                  std::abs(got.b - want.b) <= 8;
    }
    EXPECT_GE(ring, 24);
    EXPECT_EQ(floors, ring) << "the ring around the landmark shows the bare ground";
}
