// SPDX-License-Identifier: MIT
// Navigation focus on the real sample city: the route overlay that abstraction
// cannot hide, the corridor lens along it, circular lenses (priority, soft edge, the drawn
// boundary), the camera lens and focus-relative LOA distances.
#include "RenderHarness.h"
#include "TestPacks.h"
#include "io/OsmReader.h"
#include "lens/LensStack.h"
#include "model/model.h"

#include <loamap/Geodesy.h>
#include <loamap/MapRenderer.h>
#include <loamap/Route.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

using namespace loamap;
using loamap::testing::inspect;

class RouteLensGLTest : public test::GlTest {};

namespace {

constexpr int W = 1024, H = 768;

// A car route across the sample city (both ends on the large car network: the south-west of
// Fontvieille is a separate one).
std::vector<glm::dvec2> sampleRoute(const pack::Manifest &m) {
    const auto enu = [&](double lat, double lon) {
        return glm::dvec2(geodeticToEnu(m.origin.latDeg, m.origin.lonDeg, m.origin.heightM, lat,
                                        lon, m.origin.heightM));
    };
    auto r = shortestRoute(m.roads, enu(43.7330, 7.4190), enu(43.7440, 7.4290));
    EXPECT_TRUE(r) << (r ? "" : r.error().message);
    return r ? r->pointsM : std::vector<glm::dvec2>{};
}

double segmentDistance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    const glm::dvec2 d = b - a;
    const double len2 = glm::dot(d, d);
    const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
    return glm::distance(p, a + t * d);
}

bool segmentsCross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
    auto side = [](glm::dvec2 p, glm::dvec2 q, glm::dvec2 r) {
        return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
    };
    return side(a, b, c) * side(a, b, d) <= 0.0 && side(c, d, a) * side(c, d, b) <= 0.0;
}

// Exact distance from a footprint's bounds (x0, y0, x1, y1) to a polyline (0 when they meet).
double boundsDistance(const std::array<float, 4> &b, const std::vector<glm::dvec2> &line) {
    const glm::dvec2 c[4] = {{b[0], b[1]}, {b[2], b[1]}, {b[2], b[3]}, {b[0], b[3]}};
    double best = 1e300;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const glm::dvec2 p = line[i], q = line[i + 1];
        if (p.x >= b[0] && p.x <= b[2] && p.y >= b[1] && p.y <= b[3]) return 0.0;
        for (int k = 0; k < 4; ++k) {
            if (segmentsCross(p, q, c[k], c[(k + 1) % 4])) return 0.0;
            best = std::min({best, segmentDistance(c[k], p, q),
                             segmentDistance(p, c[k], c[(k + 1) % 4]),
                             segmentDistance(q, c[k], c[(k + 1) % 4])});
        }
    }
    return best;
}

std::set<std::uint32_t> visibleIds(MapRenderer &map) {
    const auto ids = inspect(map).renderIds(W, H);
    std::set<std::uint32_t> out;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            out.insert(test::idAt(ids, W, x, y));
    return out;
}

std::map<std::uint32_t, const pack::Feature *> byId(const pack::Manifest &m) {
    std::map<std::uint32_t, const pack::Feature *> out;
    for (const pack::Feature &f : m.features)
        out[f.id] = &f;
    return out;
}

// The ground point (z = 0) under pixel (x + 0.5, y + 0.5), y down.
glm::dvec2 groundAt(const Camera &cam, int x, int y) {
    const glm::dmat4 inv = glm::inverse(cam.viewProjection(double(W) / H));
    const double nx = (x + 0.5) / W * 2.0 - 1.0, ny = 1.0 - (y + 0.5) / H * 2.0;
    glm::dvec4 a = inv * glm::dvec4(nx, ny, -1.0, 1.0), b = inv * glm::dvec4(nx, ny, 1.0, 1.0);
    const glm::dvec3 p = glm::dvec3(a) / a.w, q = glm::dvec3(b) / b.w;
    const double t = p.z / (p.z - q.z);
    return glm::dvec2(p + t * (q - p));
}

std::vector<std::array<float, 4>> onlyLoa(std::size_t loas, std::size_t k) {
    std::vector<std::array<float, 4>> r(loas, {test::kInf, test::kInf, test::kInf, test::kInf});
    r[k] = {0.0f, 0.0f, test::kInf, test::kInf};
    return r;
}

} // namespace

namespace {

// The corridor's acceptance on one city: from far above (LOA1 blocks everywhere by
// distance), at least 70 % of the buildings within 30 m of the route are drawn with it and at
// most 10 % without; blocks far from it stay; no block is drawn inside the corridor.
void checkCorridor(const std::shared_ptr<const pack::PackReader> &pack,
                   const std::vector<glm::dvec2> &route) {
    const pack::Manifest &m = pack->manifest();
    ASSERT_GE(route.size(), 2u);
    std::array<double, 4> box{1e300, 1e300, -1e300, -1e300};
    for (const glm::dvec2 &p : route)
        box = {std::min(box[0], p.x), std::min(box[1], p.y), std::max(box[2], p.x),
               std::max(box[3], p.y)};
    // Straight above, far enough for LOA1 blocks everywhere by distance (and the route in
    // view).
    const double height = std::max({2500.0, 1.5 * (box[2] - box[0]), 1.5 * (box[3] - box[1])});
    ASSERT_GT(height, m.loas[1].rangeM[1]);
    const Camera cam = Camera::lookAt(
        glm::dvec3(0.5 * (box[0] + box[2]), 0.5 * (box[1] + box[3]), 0.0), height, 90.0, 0.0);
    // Without landmark enhancement: the route's turns promote other landmarks, whose squeeze
    // zones would clip other blocks (LandmarkGLTest covers those).
    MapOptions o;
    o.landmarks.enabled = false;
    auto map = MapRenderer::create(pack, o);
    ASSERT_TRUE(map);
    (*map)->setCamera(cam);
    const std::set<std::uint32_t> without = visibleIds(**map);
    ASSERT_TRUE((*map)->setRoute(route));
    EXPECT_EQ((*map)->lensCount(), 2u); // corridor and destination
    const std::set<std::uint32_t> with = visibleIds(**map);
    const auto features = byId(m);
    int near = 0, nearWith = 0, nearWithout = 0, farBlocks = 0, farBlocksWith = 0;
    for (const pack::Feature &f : m.features) {
        const double d = boundsDistance(f.boundsM, route);
        if (f.kind == pack::FeatureKind::Building && d <= 30.0) {
            ++near;
            nearWith += with.count(f.id) ? 1 : 0;
            nearWithout += without.count(f.id) ? 1 : 0;
        }
        if (f.kind == pack::FeatureKind::Block && f.loa == 1 && d > 150.0 && without.count(f.id)) {
            ++farBlocks;
            farBlocksWith += with.count(f.id) ? 1 : 0;
        }
        // No block has a fragment inside the corridor: each drawn block's bounds stay out of
        // it (2 m: the corridor's distance field is bilinear over ~10 m texels).
        if (f.kind == pack::FeatureKind::Block && with.count(f.id)) {
            EXPECT_GE(d, 40.0 - 2.0) << "block " << f.id << " is drawn inside the corridor";
        }
    }
    ASSERT_GT(near, 20);
    EXPECT_GE(nearWith, 0.7 * near) << nearWith << " of " << near;
    EXPECT_LE(nearWithout, 0.1 * near) << nearWithout << " of " << near;
    ASSERT_GT(farBlocks, 5);
    EXPECT_EQ(farBlocksWith, farBlocks) << "blocks far from the route stay blocks";
    // Clearing the route removes its lenses and the city is as before.
    (*map)->clearRoute();
    EXPECT_EQ((*map)->lensCount(), 0u);
    EXPECT_EQ(visibleIds(**map), without);
}

} // namespace

TEST_F(RouteLensGLTest, TheCorridorShowsTheBuildingsAlongTheRouteFromFarAway) {
    target(W, H);
    checkCorridor(test::monaco(), sampleRoute(test::monaco()->manifest()));
}

TEST_F(RouteLensGLTest, TheCorridorWorksOnASecondCity) {
    target(W, H);
    auto data = prep::readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/Helsinki.osm.pbf", {});
    ASSERT_TRUE(data);
    const auto pack = test::packFrom(std::move(*data));
    const pack::RoadNetwork &n = pack->manifest().roads;
    // The first car route of 800 m or more between deterministic pairs of car-road nodes.
    std::vector<glm::dvec2> nodes;
    for (const pack::NetworkRoad &r : n.roads)
        if (r.roadClass >= 1)
            for (std::uint32_t k : r.nodes)
                nodes.emplace_back(n.nodesM[k][0], n.nodesM[k][1]);
    ASSERT_GT(nodes.size(), 100u);
    std::vector<glm::dvec2> route;
    for (std::size_t i = 0; i < 50 && route.empty(); ++i) {
        const glm::dvec2 a = nodes[(i * 7919) % nodes.size()],
                         b = nodes[(i * 104729 + 17) % nodes.size()];
        if (glm::distance(a, b) < 800.0) continue;
        if (auto r = shortestRoute(n, a, b)) route = r->pointsM;
    }
    checkCorridor(pack, route);
}

TEST_F(RouteLensGLTest, TheRouteShowsHalfStrengthWhereBuildingsHideIt) {
    tools::Headless *h = target(W, H);
    const auto pack = test::monaco();
    const pack::Manifest &m = pack->manifest();
    const std::vector<glm::dvec2> route = sampleRoute(m);
    ASSERT_GE(route.size(), 2u);
    const Camera cam = Camera::lookAt(glm::dvec3(-300.0, -200.0, 0.0), 700.0, 25.0, 20.0);
    MapOptions o;
    o.route.corridor = false; // the same city with and without the ribbon
    o.loa.snap = true;        // opaque: a fading block would be in the id pass but not in depth
    // Only the ribbon differs: no labels, POIs or attribution over it (the route re-ranks them).
    o.labels.enabled = false, o.labels.attribution = false;
    auto map = MapRenderer::create(pack, o);
    ASSERT_TRUE(map);
    (*map)->setCamera(cam);
    const auto before = test::renderRgba(*h, **map, W, H);
    const auto ids = inspect(**map).renderIds(W, H);
    ASSERT_TRUE((*map)->setRoute(route));
    const auto after = test::renderRgba(*h, **map, W, H);
    const glm::dvec3 c = glm::dvec3(o.route.colour) * 255.0;
    const auto features = byId(m);
    int hidden = 0, hiddenHalf = 0, shown = 0, shownFull = 0;
    std::set<std::pair<int, int>> seen;
    for (std::size_t i = 0; i + 1 < route.size(); ++i)
        for (double t = 0.0; t < 1.0; t += 0.05) {
            const glm::dvec2 p = glm::mix(route[i], route[i + 1], t);
            const glm::dvec3 px = cam.projectToPixel(glm::dvec3(p, 1.0), W, H);
            const int x = int(px.x), y = int(px.y);
            if (x < 2 || y < 2 || x >= W - 2 || y >= H - 2 || px.z > 1.0 ||
                !seen.insert({x, y}).second)
                continue;
            // The ribbon's share a = (after - before) / (route - before), on the channel
            // where the route colour differs most from what it covers.
            const std::size_t k = (std::size_t(y) * W + x) * 4;
            int ch = 0;
            for (int j = 1; j < 3; ++j)
                if (std::abs(c[j] - before[k + j]) > std::abs(c[ch] - before[k + ch])) ch = j;
            if (std::abs(c[ch] - before[k + ch]) < 60.0) continue; // too alike to measure
            const double a = (after[k + ch] - before[k + ch]) / (c[ch] - before[k + ch]);
            const auto it = features.find(test::idAt(ids, W, x, y));
            const bool standing =
                it != features.end() && (it->second->kind == pack::FeatureKind::Building ||
                                         it->second->kind == pack::FeatureKind::Block ||
                                         it->second->kind == pack::FeatureKind::Landmark);
            if (standing) {
                ++hidden;
                hiddenHalf += std::abs(a - o.route.hiddenAlpha) <= 0.12 ? 1 : 0;
            } else {
                ++shown;
                shownFull += a >= 0.9 ? 1 : 0;
            }
        }
    ASSERT_GE(hidden, 20) << "the view should hide parts of the route";
    ASSERT_GE(shown, 100);
    EXPECT_GE(hiddenHalf, 0.85 * hidden) << hiddenHalf << " of " << hidden;
    EXPECT_GE(shownFull, 0.9 * shown) << shownFull << " of " << shown;
}

TEST_F(RouteLensGLTest, ACircularLensCutPerFragmentFollowsTheCircleWithinAPixel) {
    target(W, H);
    const auto pack = test::monaco();
    const pack::Manifest &m = pack->manifest();
    // Nearly orthographic from above (5 degree field of view) so a roof's parallax stays
    // under a pixel: 1.2 km across, 1.17 m per pixel.
    Camera cam = Camera::lookAt(glm::dvec3(-200.0, -100.0, 0.0), 13700.0, 90.0, 0.0);
    cam.fovYDeg = 5.0;
    const double R = 300.0;
    auto render = [&](std::size_t loa, bool lens) {
        MapOptions o;
        o.loa.rangeOverrides = onlyLoa(m.loas.size(), loa);
        o.loa.lensCut = LensCut::Fragment;
        auto map = MapRenderer::create(pack, o);
        EXPECT_TRUE(map);
        if (lens) {
            GeneralizationLens l;
            l.centreM = {-200.0, -100.0};
            l.radiusM = R;
            l.loa = 0;
            EXPECT_TRUE((*map)->addLens(l));
        }
        (*map)->setCamera(cam);
        return inspect(**map).renderIds(W, H);
    };
    const auto inner = render(0, false), outer = render(1, false), lensed = render(1, true);
    const double pxM = 2.0 * 13700.0 * std::tan(glm::radians(2.5)) / H;
    // Flat features only (roads, areas, ground): a roof's pixel is not where its ground is.
    const auto features = byId(m);
    auto flat = [&](std::uint32_t id) {
        auto it = features.find(id);
        if (it == features.end()) return true;
        const pack::FeatureKind k = it->second->kind;
        return k == pack::FeatureKind::Road || k == pack::FeatureKind::Water ||
               k == pack::FeatureKind::Green || k == pack::FeatureKind::Ground;
    };
    int checked = 0, wrong = 0, telling = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const std::uint32_t in = test::idAt(inner, W, x, y), out = test::idAt(outer, W, x, y);
            if (!flat(in) || !flat(out)) continue;
            const double r = glm::distance(groundAt(cam, x, y), glm::dvec2(-200.0, -100.0));
            const std::uint32_t got = test::idAt(lensed, W, x, y);
            if (std::abs(r - R) <= pxM) continue; // the boundary pixel itself
            const std::uint32_t want = r < R ? in : out;
            ++checked;
            telling += in != out && std::abs(r - R) <= 20.0 * pxM;
            wrong += got != want;
        }
    ASSERT_GT(telling, 200) << "LOA0 and LOA1 must differ near the circle for this to test";
    EXPECT_EQ(wrong, 0) << wrong << " of " << checked << " pixels differ farther than 1 px";
}

TEST_F(RouteLensGLTest, PrioritySoftEdgesAndWholeFeatures) {
    target(W, H);
    const auto pack = test::monaco();
    const pack::Manifest &m = pack->manifest();
    const auto features = byId(m);
    const Camera cam = Camera::lookAt(glm::dvec3(-200.0, -100.0, 0.0), 2000.0, 90.0, 0.0);
    auto loasSeen = [&](const std::vector<GeneralizationLens> &lenses, glm::dvec2 at, double r) {
        MapOptions o;
        o.loa.rangeOverrides = onlyLoa(m.loas.size(), 1);
        auto map = MapRenderer::create(pack, o);
        EXPECT_TRUE(map);
        for (const GeneralizationLens &l : lenses)
            EXPECT_TRUE((*map)->addLens(l));
        (*map)->setCamera(cam);
        std::map<int, int> count; // LOA -> buildings and blocks seen within r of `at`
        for (std::uint32_t id : visibleIds(**map)) {
            auto it = features.find(id);
            if (it == features.end() || (it->second->kind != pack::FeatureKind::Building &&
                                         it->second->kind != pack::FeatureKind::Block))
                continue;
            const auto &b = it->second->boundsM; // the distance from `at` to its bounds
            const glm::dvec2 q(std::clamp(at.x, double(b[0]), double(b[2])),
                               std::clamp(at.y, double(b[1]), double(b[3])));
            if (glm::distance(q, at) < r) count[it->second->loa]++;
        }
        return count;
    };
    GeneralizationLens detail, coarse;
    detail.centreM = {-200.0, -100.0}, detail.radiusM = 250.0, detail.loa = 0;
    coarse.centreM = {-200.0, -100.0}, coarse.radiusM = 120.0, coarse.loa = 2;
    // The higher priority wins where they overlap.
    detail.priority = 1, coarse.priority = 2;
    auto a = loasSeen({detail, coarse}, {-200.0, -100.0}, 60.0);
    EXPECT_GT(a[2], 0);
    EXPECT_EQ(a[0], 0);
    detail.priority = 3;
    auto b = loasSeen({detail, coarse}, {-200.0, -100.0}, 60.0);
    GeneralizationLens everywhere = detail;
    everywhere.radiusM = 5000.0;
    const int all = loasSeen({everywhere}, {-200.0, -100.0}, 60.0)[0];
    ASSERT_GE(all, 3);
    EXPECT_EQ(b[0], all) << "every building near the centre";
    EXPECT_EQ(b[2], 0);
    // A soft edge of S shows in the id pass (alpha >= 1/2) what a hard lens S/2 larger shows.
    GeneralizationLens soft = detail, hard = detail;
    soft.softM = 200.0;
    hard.radiusM += 100.0;
    MapOptions o;
    o.loa.rangeOverrides = onlyLoa(m.loas.size(), 1);
    std::set<std::uint32_t> ids[2];
    int k = 0;
    for (const GeneralizationLens *l : {&soft, &hard}) {
        auto map = MapRenderer::create(pack, o);
        ASSERT_TRUE(map);
        ASSERT_TRUE((*map)->addLens(*l));
        (*map)->setCamera(cam);
        ids[k++] = visibleIds(**map);
    }
    EXPECT_EQ(ids[0], ids[1]);
    // Per feature, a building is never cut: every LOA0 building seen is seen whole, i.e. the
    // lens shows it or not by its block, and no block and building of one cell both show.
    for (std::uint32_t id : ids[0]) {
        auto it = features.find(id);
        if (it == features.end() || it->second->kind != pack::FeatureKind::Building) continue;
        if (it->second->generalizesTo) {
            EXPECT_FALSE(ids[0].count(it->second->generalizesTo))
                << "building " << id << " and its block " << it->second->generalizesTo;
        }
    }
}

TEST_F(RouteLensGLTest, TheCameraLensFollowsTheLookAtAndFocusDistancesKeepDetail) {
    target(W, H);
    const auto pack = test::monaco();
    const pack::Manifest &m = pack->manifest();
    const auto features = byId(m);
    auto buildingsNear = [&](const std::set<std::uint32_t> &ids, glm::dvec2 at, double r) {
        int n = 0;
        for (std::uint32_t id : ids) {
            auto it = features.find(id);
            if (it == features.end() || it->second->kind != pack::FeatureKind::Building) continue;
            const auto &b = it->second->boundsM;
            n += glm::distance(glm::dvec2(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3])), at) < r;
        }
        return n;
    };
    const glm::dvec2 p0(-300.0, -200.0), p1(300.0, 300.0);
    auto map = MapRenderer::create(pack);
    ASSERT_TRUE(map);
    GeneralizationLens cameraLens;
    cameraLens.anchor = LensAnchor::LookAt;
    cameraLens.radiusM = 150.0;
    ASSERT_TRUE((*map)->addLens(cameraLens));
    (*map)->setCamera(Camera::lookAt(glm::dvec3(p0, 0.0), 2500.0, 90.0, 0.0));
    const auto at0 = visibleIds(**map);
    (*map)->setCamera(Camera::lookAt(glm::dvec3(p1, 0.0), 2500.0, 90.0, 0.0));
    const auto at1 = visibleIds(**map);
    // What LOA0 shows there without lenses, from the same cameras.
    MapOptions detailed;
    detailed.loa.rangeOverrides = onlyLoa(m.loas.size(), 0);
    auto base = MapRenderer::create(pack, detailed);
    ASSERT_TRUE(base);
    (*base)->setCamera(Camera::lookAt(glm::dvec3(p0, 0.0), 2500.0, 90.0, 0.0));
    const int all0 = buildingsNear(visibleIds(**base), p0, 100.0);
    (*base)->setCamera(Camera::lookAt(glm::dvec3(p1, 0.0), 2500.0, 90.0, 0.0));
    const int all1 = buildingsNear(visibleIds(**base), p1, 100.0);
    ASSERT_GE(all0, 3);
    ASSERT_GE(all1, 3);
    EXPECT_EQ(buildingsNear(at0, p0, 100.0), all0);
    EXPECT_EQ(buildingsNear(at0, p1, 100.0), 0);
    EXPECT_EQ(buildingsNear(at1, p1, 100.0), all1);
    EXPECT_EQ(buildingsNear(at1, p0, 100.0), 0);
    // Focus-relative distance: a low camera 2.5 km away shows blocks at the look-at by the
    // eye's distance, buildings by the focus' (the look-at is 0 m from itself).
    const Camera low = Camera::lookAt(glm::dvec3(p0, 0.0), 2500.0, 30.0, 20.0);
    int near[2];
    for (const LodReference ref : {LodReference::Eye, LodReference::Focus}) {
        MapOptions o;
        o.loa.reference = ref;
        auto mm = MapRenderer::create(pack, o);
        ASSERT_TRUE(mm);
        (*mm)->setCamera(low);
        EXPECT_EQ(inspect(**mm).loaReference(),
                  ref == LodReference::Eye ? low.eyeEnu : low.targetEnu);
        near[int(ref)] = buildingsNear(visibleIds(**mm), p0, 150.0);
    }
    EXPECT_EQ(near[0], 0);
    EXPECT_GT(near[1], 10);
    // A lens anchored to the user's position follows the fixes, not the camera.
    auto loc = MapRenderer::create(pack);
    ASSERT_TRUE(loc);
    GeneralizationLens here;
    here.anchor = LensAnchor::Location;
    here.radiusM = 150.0;
    ASSERT_TRUE((*loc)->addLens(here));
    (*loc)->update(Camera::lookAt(glm::dvec3(p0, 0.0), 2500.0, 90.0, 0.0), 1.0);
    const pack::Origin &o = m.origin;
    for (const glm::dvec2 p : {p1, p0}) {
        const glm::dvec2 ll = test::latLonOf(o, p);
        Location fix;
        fix.latDeg = ll.x, fix.lonDeg = ll.y, fix.accuracyM = 0.0, fix.timeS = 1.0;
        (*loc)->clearLocation();
        ASSERT_TRUE((*loc)->setLocation(fix));
        const auto ids = visibleIds(**loc);
        const glm::dvec2 other = p == p0 ? p1 : p0;
        EXPECT_EQ(buildingsNear(ids, p, 100.0), p == p0 ? all0 : all1) << "detail at the user";
        EXPECT_EQ(buildingsNear(ids, other, 100.0), 0) << "blocks elsewhere";
    }
    // Focus-relative distances are measured from the user's position where there is one.
    MapOptions focus;
    focus.loa.reference = LodReference::Focus;
    auto f = MapRenderer::create(pack, focus);
    ASSERT_TRUE(f);
    (*f)->update(low, 1.0);
    EXPECT_EQ(inspect(**f).loaReference(), low.targetEnu);
    Location user;
    const glm::dvec2 ll1 = test::latLonOf(o, p1);
    user.latDeg = ll1.x, user.lonDeg = ll1.y, user.timeS = 1.0;
    ASSERT_TRUE((*f)->setLocation(user));
    EXPECT_LT(glm::distance(glm::dvec2(inspect(**f).loaReference()), p1), 0.01);
}

TEST_F(RouteLensGLTest, BadRoutesAndLensesAreClearErrors) {
    target(W, H);
    const auto pack = test::monaco();
    auto map = MapRenderer::create(pack);
    ASSERT_TRUE(map);
    auto expectBad = [&](const std::vector<glm::dvec2> &pts, const char *words) {
        auto r = (*map)->setRoute(pts);
        ASSERT_FALSE(r);
        EXPECT_EQ(r.error().code, ErrorCode::InvalidArgument);
        EXPECT_NE(r.error().message.find(words), std::string::npos) << r.error().message;
    };
    expectBad({{0.0, 0.0}}, "at least 2 points");
    expectBad({{0.0, 0.0}, {std::nan(""), 0.0}}, "not finite");
    expectBad({{0.0, 0.0}, {50000.0, 0.0}}, "outside the pack");
    EXPECT_TRUE((*map)->route().empty());
    GeneralizationLens l;
    l.loa = 99;
    auto a = (*map)->addLens(l);
    ASSERT_FALSE(a);
    EXPECT_NE(a.error().message.find("LOA 99"), std::string::npos);
    l.loa = 0;
    l.shape = LensShape::Polygon;
    l.pointsM = {{0, 0}, {1, 1}};
    EXPECT_FALSE((*map)->addLens(l));
    EXPECT_FALSE((*map)->updateLens(12345, l));
    EXPECT_FALSE((*map)->removeLens(12345));
    l.shape = LensShape::Circle;
    for (std::size_t i = 0; i < kMaxLenses; ++i)
        EXPECT_TRUE((*map)->addLens(l));
    EXPECT_FALSE((*map)->addLens(l)); // full
}

TEST_F(RouteLensGLTest, MovingALensIsAUniformUpdate) {
    target(W, H);
    LensStack stack(3, 100.0);
    GeneralizationLens line;
    line.shape = LensShape::Polyline;
    line.pointsM = {{0.0, 0.0}, {300.0, 0.0}, {300.0, 200.0}};
    line.radiusM = 40.0;
    auto id = stack.add(line);
    ASSERT_TRUE(id);
    stack.fields();
    EXPECT_EQ(stack.uploads(), 1u);
    // Offset, LOA, priority and anchor are uniforms: nothing is re-rasterized.
    line.offsetM = {120.0, -50.0};
    line.loa = 2;
    line.priority = 7;
    ASSERT_TRUE(stack.update(*id, line));
    stack.fields();
    EXPECT_EQ(stack.uploads(), 1u);
    const gl::LensBlock b = stack.block({0.0, 0.0}, false);
    EXPECT_EQ(b.count[0], 1);
    EXPECT_FLOAT_EQ(b.place[0][0], 120.0f);
    EXPECT_FLOAT_EQ(b.shape[0][1], 2.0f);
    // A new shape is rasterized once.
    line.pointsM.push_back({0.0, 200.0});
    ASSERT_TRUE(stack.update(*id, line));
    stack.fields();
    stack.fields();
    EXPECT_EQ(stack.uploads(), 2u);
    // Anchored at the look-at, the translation follows the camera.
    line.anchor = LensAnchor::LookAt;
    ASSERT_TRUE(stack.update(*id, line));
    EXPECT_FLOAT_EQ(stack.block({1000.0, 0.0}, false).place[0][0], 1120.0f);
    EXPECT_EQ(stack.uploads(), 2u);
}

TEST_F(RouteLensGLTest, AFieldOnARouteOfTwentyKilometresFollowsTheViewAndHoldsTheCorridor) {
    // A 20 km route zig-zagging across 14 km: over its whole bounds a texel would be 55 m, more
    // than the corridor's 40 m half-width. About the look-at the field keeps 10 m texels.
    target(W, H);
    LensStack stack(3, 100.0);
    GeneralizationLens corridor;
    corridor.shape = LensShape::Polyline;
    for (int k = 0; k <= 20; ++k)
        corridor.pointsM.push_back({700.0 * k, k % 2 ? 600.0 : 0.0});
    corridor.radiusM = 40.0;
    ASSERT_TRUE(stack.add(corridor));
    // The worst error of the shaders' distance against the exact one, 200 m about `at`, on
    // points within 100 m of the route.
    const auto worstNear = [&](glm::dvec2 at) {
        const LensStack::Placed p = stack.placed(at).front();
        double worst = 0.0;
        for (double dx = -200.0; dx <= 200.0; dx += 7.0)
            for (double dy = -200.0; dy <= 200.0; dy += 7.0) {
                const glm::dvec2 q = at + glm::dvec2(dx, dy);
                const double exact = shapeDistance(corridor, q);
                if (std::abs(exact) < 60.0)
                    worst = std::max(worst, std::abs(p.distance(q) - exact));
            }
        return worst;
    };
    const glm::dvec2 a(3500.0 + 350.0, 300.0), b(11200.0 + 350.0, 300.0); // on the route
    EXPECT_GT(worstNear(a), 10.0) << "the whole-bounds field is too coarse";
    stack.followView(a);
    EXPECT_LT(worstNear(a), 3.0) << "about the look-at the corridor holds";
    const std::size_t before = stack.uploads();
    stack.fields();
    EXPECT_EQ(stack.uploads(), before + 1);
    stack.followView(a + glm::dvec2(100.0, 0.0)); // within a quarter window: kept
    stack.fields();
    EXPECT_EQ(stack.uploads(), before + 1);
    stack.followView(b); // 7.7 km on: the window follows
    EXPECT_LT(worstNear(b), 3.0);
    stack.fields();
    EXPECT_EQ(stack.uploads(), before + 2);
    // A short route keeps its one field over its bounds.
    GeneralizationLens shortRoute = corridor;
    shortRoute.pointsM = {{0.0, 0.0}, {900.0, 400.0}};
    LensStack small(3, 100.0);
    ASSERT_TRUE(small.add(shortRoute));
    small.followView({450.0, 200.0});
    small.fields();
    EXPECT_EQ(small.uploads(), 1u);
}
