// SPDX-License-Identifier: MIT
// Caged displacement (landmarks/LandmarkCages.h) on the bundled cities (© OpenStreetMap
// contributors, ODbL): at the distances where landmarks are enlarged, no enlarged landmark
// (its circle of scale x r about its displaced centre, which holds its footprint) reaches onto
// a road of the LOA shown where it stands, nor onto the route's streets; without the cages
// some do. The same across the sample's two halves shown together.
#include "RegionPacks.h"
#include "RenderHarness.h"
#include "TestPacks.h"
#include "io/OsmReader.h"

#include <loamap/MapRenderer.h>
#include <loamap/Route.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

using namespace loamap;
using loamap::testing::inspect;

namespace {

class LandmarkCageGLTest : public test::GlTest {};

// The road half widths the cages assume: loamap-pack's default --half-widths per class.
constexpr float kHalfWidthM[6] = {2.0f, 4.0f, 5.0f, 6.0f, 8.0f, 12.0f};
constexpr float kRouteHalfWidthM = 6.0f;
constexpr float kSlackM = 0.25f; // float noise and the pushes' last step

float segmentDistance(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    const glm::vec2 ab = b - a;
    const float len2 = glm::dot(ab, ab);
    const float t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
    return glm::distance(p, a + t * ab);
}

// The LOA with the largest contribution at d (ties: the finer), from the pack's ranges.
std::uint32_t dominant(const pack::Manifest &m, float d) {
    std::uint32_t best = 0;
    float bestC = -1.0f;
    for (std::uint32_t k = 0; k < m.loas.size(); ++k) {
        const auto &r = m.loas[k].rangeM;
        float c = 0.0f;
        if (d >= r[0] && d <= r[3])
            c = d < r[1]    ? (d - r[0]) / std::max(r[1] - r[0], 1e-3f)
                : d <= r[2] ? 1.0f
                            : (r[3] - d) / std::max(r[3] - r[2], 1e-3f);
        if (c > bestC) bestC = c, best = k;
    }
    return best;
}

struct Count {
    int enlarged = 0, onRoads = 0, onRoute = 0;
};

// The enlarged landmarks of `map` (every pack's, in the first pack's frame `m`) from around
// `c`, and those of them on a road of `net` of the LOA shown where they stand or on `route`.
Count count(MapRenderer &map, const pack::Manifest &m, const pack::RoadNetwork &net, glm::dvec2 c,
            double side, const std::vector<glm::dvec2> &route) {
    Count n;
    const std::vector<std::shared_ptr<const pack::PackReader>> packs = map.packs();
    for (double share : {0.4, 0.8, 1.6})
        for (double heading : {20.0}) {
            const Camera cam = Camera::lookAt(glm::dvec3(c, 0.0), share * side, 50.0, heading);
            map.setCamera(cam);
            for (int i = 0; i < 30; ++i) // the displacement settles (a step a frame)
                map.render(160, 120);
            for (std::uint32_t pk = 0; pk < packs.size(); ++pk)
                for (const LandmarkState &l : inspect(map).activeLandmarks(pk)) {
                    if (l.scale <= 1.0001f) continue;
                    ++n.enlarged;
                    const glm::vec2 p = glm::vec2(test::carried(
                        packs[pk]->manifest(), m, glm::dvec2(l.centreEnu + l.offsetM)));
                    const glm::vec2 at =
                        glm::vec2(test::carried(packs[pk]->manifest(), m, glm::dvec2(l.centreEnu)));
                    const float radius = l.scale * l.radiusM - kSlackM;
                    const std::uint32_t k =
                        dominant(m, float(glm::distance(cam.eyeEnu, glm::dvec3(at, 0.0))));
                    bool road = false, onRoute = false;
                    for (const pack::NetworkRoad &r : net.roads) {
                        if (r.firstLoa == pack::kRoadNotDrawn || k < r.firstLoa || k > r.lastLoa)
                            continue;
                        for (std::size_t i = 1; i < r.nodes.size() && !road; ++i) {
                            const auto &u = net.nodesM[r.nodes[i - 1]], &v = net.nodesM[r.nodes[i]];
                            road = segmentDistance(p, {u[0], u[1]}, {v[0], v[1]}) <
                                   radius + kHalfWidthM[std::min<int>(r.roadClass, 5)];
                        }
                    }
                    for (std::size_t i = 1; i < route.size() && !onRoute; ++i)
                        onRoute = segmentDistance(p, glm::vec2(route[i - 1]), glm::vec2(route[i])) <
                                  radius + kRouteHalfWidthM;
                    n.onRoads += road, n.onRoute += onRoute;
                }
        }
    return n;
}

Count check(const std::shared_ptr<const pack::PackReader> &pack, bool cages) {
    const pack::Manifest &m = pack->manifest();
    const auto &b = m.origin.boundsM;
    const glm::dvec2 c(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]));
    const double side = std::max(b[2] - b[0], b[3] - b[1]);
    MapOptions o;
    o.landmarks.cages = cages;
    auto map = MapRenderer::create(pack, o);
    EXPECT_TRUE(map);
    // A route through the centre, between the network's nodes nearest two opposite corners.
    auto node = [&](glm::dvec2 q) {
        glm::dvec2 best(0.0);
        for (const auto &v : m.roads.nodesM)
            if (glm::distance(q, glm::dvec2(v[0], v[1])) < glm::distance(q, best))
                best = glm::dvec2(v[0], v[1]);
        return best;
    };
    const glm::dvec2 half(0.3 * (b[2] - b[0]), 0.3 * (b[3] - b[1]));
    auto route = shortestRoute(m.roads, node(c - half), node(c + half));
    EXPECT_TRUE(route) << (route ? "" : route.error().message);
    if (route) {
        EXPECT_TRUE((*map)->setRoute(route->pointsM));
    }
    return count(**map, m, m.roads, c, side, route ? route->pointsM : std::vector<glm::dvec2>{});
}

} // namespace

TEST_F(LandmarkCageGLTest, EnlargedLandmarksStayOffTheShownRoadsAndTheRoute) {
    target(160, 120);
    auto helsinki = prep::readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/Helsinki.osm.pbf", {});
    ASSERT_TRUE(helsinki);
    int uncaged = 0;
    for (const auto &[name, pack] :
         std::vector<std::pair<std::string, std::shared_ptr<const pack::PackReader>>>{
             {"monaco-latest", test::monaco()},
             {"Helsinki", test::packFrom(std::move(*helsinki))}}) {
        SCOPED_TRACE(name);
        const Count on = check(pack, true), off = check(pack, false);
        EXPECT_GT(on.enlarged, 0);
        EXPECT_EQ(on.onRoads, 0) << "of " << on.enlarged << " enlarged";
        EXPECT_EQ(on.onRoute, 0) << "of " << on.enlarged << " enlarged";
        uncaged += off.onRoads + off.onRoute;
        std::printf("%s: caged %d enlarged, uncaged %d enlarged, %d on roads, %d on the route\n",
                    name.c_str(), on.enlarged, off.enlarged, off.onRoads, off.onRoute);
    }
    EXPECT_GT(uncaged, 0) << "without cages some enlarged landmark reaches onto a road";
}

// Several packs: the cages are made of every pack's roads (their networks joined in the first
// pack's frame), so the east half's enlarged landmarks keep off the roads too, the roads of the
// west half across the cut included; without the cages some reach onto one.
TEST_F(LandmarkCageGLTest, AcrossPacksEveryPacksLandmarksStayOffEveryPacksRoads) {
    target(160, 120);
    const auto &[west, east] = test::halves();
    ASSERT_TRUE(west && east);
    const pack::Manifest &m = west->manifest();
    const auto &whole = test::monaco()->manifest().origin.boundsM;
    const glm::dvec2 c =
        test::carried(test::monaco()->manifest(), m,
                      glm::dvec2(0.5 * (whole[0] + whole[2]), 0.5 * (whole[1] + whole[3])));
    const double side = std::max(whole[2] - whole[0], whole[3] - whole[1]);
    Count n[2];
    for (const bool cages : {true, false}) {
        MapOptions o;
        o.landmarks.cages = cages;
        auto map = MapRenderer::create(west, o);
        ASSERT_TRUE(map);
        ASSERT_TRUE((*map)->addPack(east));
        n[cages] = count(**map, m, (*map)->roadNetwork(), c, side, {});
    }
    EXPECT_GT(n[1].enlarged, 0);
    EXPECT_EQ(n[1].onRoads, 0) << "of " << n[1].enlarged << " enlarged";
    EXPECT_GT(n[0].onRoads, 0) << "without cages some enlarged landmark reaches onto a road";
    std::printf("two packs: caged %d enlarged, uncaged %d enlarged, %d on roads\n", n[1].enlarged,
                n[0].enlarged, n[0].onRoads);
}
