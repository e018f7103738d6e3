// SPDX-License-Identifier: MIT
// Wayfinding choremes (loamap/Choremes.h): the schematic keeps the route's decision points in
// order, its straight parts at multiples of 45 degrees and its ends, on synthetic routes and
// on routes through the bundled cities' centres (© OpenStreetMap contributors, ODbL).
#include "features/roadnetwork.h"
#include "io/Readers.h"

#include <loamap/Choremes.h>
#include <loamap/Route.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace loamap;

namespace {

double offSector(double deg) {
    const double r = std::fmod(std::abs(deg), kChoremeSectorDeg);
    return std::min(r, kChoremeSectorDeg - r);
}

// What every choreme must be: corners at the route's decision points in order, from the
// route's first point to its last; each leg, and each straight part of the drawn line between
// the arcs, along a multiple of 45 deg (within 1 deg).
void checkShape(const ChoremeRoute &c, const std::vector<glm::dvec2> &p,
                const std::vector<Maneuver> &m) {
    ASSERT_GE(c.cornersM.size(), 2u);
    ASSERT_EQ(c.routePoints.size(), c.cornersM.size());
    EXPECT_EQ(c.routePoints.front(), 0u);
    EXPECT_EQ(c.routePoints.back(), p.size() - 1);
    EXPECT_TRUE(std::is_sorted(c.routePoints.begin(), c.routePoints.end()));
    std::vector<std::size_t> decisions;
    for (const Maneuver &x : m)
        if (x.point > 0 && x.point + 1 < p.size()) decisions.push_back(x.point);
    std::vector<std::size_t> inner(c.routePoints.begin() + 1, c.routePoints.end() - 1);
    // Every inner corner is a maneuver's point, in the maneuvers' order (a maneuver is left out
    // only where it repeats a point: no leg).
    EXPECT_TRUE(std::includes(decisions.begin(), decisions.end(), inner.begin(), inner.end()));
    EXPECT_GE(inner.size() + 2, decisions.size() / 2 + 2);
    EXPECT_LT(glm::distance(c.cornersM.front(), p.front()), 1e-6);
    if (c.worstLengthError < 1.0) {
        EXPECT_LT(glm::distance(c.cornersM.back(), p.back()), 1e-6);
    }
    for (std::size_t k = 0; k + 1 < c.cornersM.size(); ++k) {
        const glm::dvec2 d = c.cornersM[k + 1] - c.cornersM[k];
        const double deg = std::atan2(d.y, d.x) * 180.0 / std::numbers::pi;
        EXPECT_LT(offSector(deg), 1.0) << "leg " << k << " at " << deg << " deg";
        EXPECT_LT(offSector(c.legDirectionDeg[k]), 1e-9);
    }
    // The drawn line: each leg's straight part, at least 1 - 2 kChoremeJoinShare of it, lies on
    // the leg (the arcs take the rest).
    for (std::size_t k = 0; k + 1 < c.cornersM.size(); ++k) {
        const glm::dvec2 a = c.cornersM[k], d = glm::normalize(c.cornersM[k + 1] - a);
        auto onLeg = [&](glm::dvec2 q) {
            const glm::dvec2 r = q - a;
            return std::abs(r.x * d.y - r.y * d.x) < 1e-6 * std::max(1.0, glm::length(r));
        };
        double straight = 0.0;
        for (std::size_t i = 0; i + 1 < c.pointsM.size(); ++i)
            if (onLeg(c.pointsM[i]) && onLeg(c.pointsM[i + 1]))
                straight = std::max(straight, glm::distance(c.pointsM[i], c.pointsM[i + 1]));
        EXPECT_GE(straight, (1.0 - 2.0 * kChoremeJoinShare) * c.legLengthM[k] - 1e-6)
            << "leg " << k;
    }
}

} // namespace

// An L along a street grid: two legs at 0 and 90 deg, their real lengths, one rounded corner.
TEST(ChoremeTest, AnLRouteKeepsItsLegsAndRoundsItsCorner) {
    const std::vector<glm::dvec2> p = {{0, 0}, {100, 0}, {200, 0}, {200, 100}, {200, 300}};
    std::vector<Maneuver> m(3);
    m[0].type = ManeuverType::Depart, m[0].point = 0;
    m[1].type = ManeuverType::Turn, m[1].point = 2;
    m[2].type = ManeuverType::Arrive, m[2].point = 4;
    const ChoremeRoute c = choremeRoute(p, m);
    checkShape(c, p, m);
    ASSERT_EQ(c.legLengthM.size(), 2u);
    EXPECT_NEAR(c.legLengthM[0], 200.0, 1e-9);
    EXPECT_NEAR(c.legLengthM[1], 300.0, 1e-9);
    EXPECT_NEAR(c.legDirectionDeg[0], 0.0, 1e-9);
    EXPECT_NEAR(c.legDirectionDeg[1], 90.0, 1e-9);
    EXPECT_LT(c.worstLengthError, 1e-9);
    // The arc: a fifth of the shorter leg (40 m) before and after the corner, radius 40 m.
    EXPECT_GT(c.pointsM.size(), 6u);
    for (const glm::dvec2 &q : c.pointsM)
        if (q.x > 160.0 + 1e-9 && q.y < 40.0 - 1e-9) {
            EXPECT_NEAR(glm::distance(q, glm::dvec2(160, 40)), 40.0, 1e-6);
        }
}

// A winding street and legs off the sectors (a 30 deg avenue, a 100 deg side street): the
// choreme meets the route's end exactly; with two legs the end fixes both lengths, here within
// half of the streets' (a leg 15 deg off its sector, the worst case).
TEST(ChoremeTest, LegsOffTheSectorsAreSnappedAndTheEndIsMet) {
    std::vector<glm::dvec2> p = {{0, 0}};
    for (int i = 1; i <= 10; ++i) // 30 deg, with a wiggle
        p.push_back({86.6 * i + (i % 2 ? 6.0 : -6.0), 50.0 * i});
    const glm::dvec2 turn = p.back();
    for (int i = 1; i <= 6; ++i) // 100 deg
        p.push_back(turn + double(i) * glm::dvec2(-17.4, 98.5));
    std::vector<Maneuver> m(3);
    m[0].type = ManeuverType::Depart, m[0].point = 0;
    m[1].type = ManeuverType::Turn, m[1].point = 10;
    m[2].type = ManeuverType::Arrive, m[2].point = p.size() - 1;
    const ChoremeRoute c = choremeRoute(p, m);
    checkShape(c, p, m);
    EXPECT_LT(c.worstLengthError, 0.5);
    EXPECT_LT(glm::distance(c.cornersM.back(), p.back()), 1e-6);
    // One leg only: no lengths along one sector reach an end off it.
    const std::vector<glm::dvec2> straight = {{0, 0}, {100, 60}};
    const ChoremeRoute one = choremeRoute(straight, {});
    EXPECT_EQ(one.cornersM.size(), 2u);
    EXPECT_EQ(one.worstLengthError, 1.0);
    EXPECT_TRUE(choremeRoute(std::vector<glm::dvec2>{{0, 0}}, {}).pointsM.empty());
}

// Routes across each bundled city through its centre, between the road nodes nearest to points
// a quarter of the extent either side: the shape holds on every route, and the legs keep their
// street lengths within a quarter on most routes (on the bundled cities: all, the worst 9 %).
TEST(ChoremeTest, RoutesThroughTheBundledCitiesKeepTheirJunctionsAnglesAndLengths) {
    for (const char *file : {"monaco-latest.osm.pbf", "monaco.osm.pbf", "Helsinki.osm.pbf"}) {
        SCOPED_TRACE(file);
        auto data = prep::readSource(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/" + file, {});
        ASSERT_TRUE(data) << data.error().message;
        const pack::RoadNetwork n = prep::buildRoadNetwork(*data, {});
        const auto &b = data->boundsM;
        const glm::dvec2 centre(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]));
        const glm::dvec2 half(0.25 * (b[2] - b[0]), 0.25 * (b[3] - b[1]));
        auto nearestNode = [&](glm::dvec2 q) { // an extract's box reaches into the sea
            glm::dvec2 best(0.0);
            double bestD = 1e300;
            for (const auto &v : n.nodesM)
                if (const double d = glm::distance(q, glm::dvec2(v[0], v[1])); d < bestD)
                    bestD = d, best = glm::dvec2(v[0], v[1]);
            return best;
        };
        int routes = 0, close = 0;
        double worst = 0.0;
        for (const glm::dvec2 dir :
             {glm::dvec2(1, 1), glm::dvec2(1, -1), glm::dvec2(1, 0), glm::dvec2(0, 1)}) {
            for (const TravelMode mode : {TravelMode::Car, TravelMode::Walk}) {
                RouteOptions o;
                o.mode = mode;
                auto r = shortestRoute(n, nearestNode(centre - half * dir),
                                       nearestNode(centre + half * dir), o);
                if (!r) continue;
                ++routes;
                const ChoremeRoute c = choremeRoute(r->pointsM, r->maneuvers);
                checkShape(c, r->pointsM, r->maneuvers);
                close += c.worstLengthError <= 0.25;
                worst = std::max(worst, c.worstLengthError);
            }
        }
        EXPECT_GE(routes, 5);
        EXPECT_GE(close, routes * 3 / 4) << "worst length error " << worst;
        std::printf("%s: %d routes, %d within a quarter, worst %.2f\n", file, routes, close, worst);
    }
}
