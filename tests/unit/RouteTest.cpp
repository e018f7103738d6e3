// SPDX-License-Identifier: MIT
// Routes on the pack's road network: Dijkstra against a brute-force search on a
// synthetic one-way grid, the clear errors, and a real street grid.
#include "io/OsmReader.h"
#include "model/model.h"
#include "pipeline/pipeline.h"

#include <loamap/Route.h>
#include <loamap/pack/PackReader.h>
#include <loamap/pack/PackWriter.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace loamap;
using pack::NetworkRoad;
using pack::RoadNetwork;

namespace {

constexpr int kN = 6;          // nodes per side
constexpr double kStepM = 100; // grid spacing

std::uint32_t nodeAt(int i, int j) { return std::uint32_t(j * kN + i); }

// A kN x kN street grid: one road per edge, every third one-way (either way), the first
// column a footway.
RoadNetwork grid() {
    RoadNetwork n;
    for (int j = 0; j < kN; ++j)
        for (int i = 0; i < kN; ++i)
            n.nodesM.push_back({float(i * kStepM), float(j * kStepM)});
    int k = 0;
    auto road = [&](std::uint32_t a, std::uint32_t b, bool footway) {
        NetworkRoad r;
        r.osmId = ++k;
        r.roadClass = footway ? 0 : 1;
        r.flags = k % 3 == 0            ? pack::kRoadFlagOnewayForward
                  : k % 3 == 1 && k % 2 ? pack::kRoadFlagOnewayBackward
                                        : 0;
        r.nodes = {a, b};
        n.roads.push_back(r);
    };
    for (int j = 0; j < kN; ++j)
        for (int i = 0; i < kN; ++i) {
            if (i + 1 < kN) road(nodeAt(i, j), nodeAt(i + 1, j), false);
            if (j + 1 < kN) road(nodeAt(i, j), nodeAt(i, j + 1), i == 0);
        }
    return n;
}

// Floyd-Warshall over the same rules, written out independently.
std::vector<double> allPairs(const RoadNetwork &n, TravelMode mode) {
    const std::size_t v = n.nodesM.size();
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> d(v * v, inf);
    for (std::size_t i = 0; i < v; ++i)
        d[i * v + i] = 0.0;
    for (const NetworkRoad &r : n.roads) {
        if (mode == TravelMode::Car && r.roadClass < 1) continue;
        const std::uint32_t a = r.nodes[0], b = r.nodes[1];
        const double w =
            std::hypot(n.nodesM[a][0] - n.nodesM[b][0], n.nodesM[a][1] - n.nodesM[b][1]);
        const bool car = mode == TravelMode::Car;
        if (!car || !(r.flags & pack::kRoadFlagOnewayBackward))
            d[a * v + b] = std::min(d[a * v + b], w);
        if (!car || !(r.flags & pack::kRoadFlagOnewayForward))
            d[b * v + a] = std::min(d[b * v + a], w);
    }
    for (std::size_t k = 0; k < v; ++k)
        for (std::size_t i = 0; i < v; ++i)
            for (std::size_t j = 0; j < v; ++j)
                d[i * v + j] = std::min(d[i * v + j], d[i * v + k] + d[k * v + j]);
    return d;
}

glm::dvec2 pos(const RoadNetwork &n, std::uint32_t k) { return {n.nodesM[k][0], n.nodesM[k][1]}; }

} // namespace

TEST(RouteTest, ShortestPathEqualsBruteForceAndRespectsOneway) {
    const RoadNetwork n = grid();
    for (const TravelMode mode : {TravelMode::Car, TravelMode::Walk}) {
        const auto d = allPairs(n, mode);
        const std::size_t v = n.nodesM.size();
        int reachable = 0, unreachable = 0;
        for (std::uint32_t a = 0; a < v; a += 5)
            for (std::uint32_t b = 0; b < v; b += 3) {
                if (a == b) continue;
                RouteOptions o;
                o.mode = mode;
                // Ends a metre off the node, towards the grid's inside: snapped to the node's road.
                const glm::dvec2 from = pos(n, a), to = pos(n, b);
                auto r = shortestRoute(n, from, to, o);
                if (std::isinf(d[a * v + b])) {
                    // No path from here: none at all, or one from a road of the connected
                    // network near the ends (moved there: snapM).
                    if (r) {
                        EXPECT_GT(r->snapM[0] + r->snapM[1], 1.0) << a << " -> " << b;
                    }
                    ++unreachable;
                    continue;
                }
                ASSERT_TRUE(r) << a << " -> " << b << ": " << r.error().message;
                EXPECT_LT(r->snapM[0] + r->snapM[1], 1e-3);
                EXPECT_NEAR(r->lengthM, d[a * v + b], 1e-6) << a << " -> " << b;
                double along = 0.0;
                for (std::size_t i = 1; i < r->pointsM.size(); ++i)
                    along += glm::distance(r->pointsM[i - 1], r->pointsM[i]);
                EXPECT_NEAR(along, r->lengthM, 1e-6);
                EXPECT_LT(glm::distance(r->pointsM.front(), from), 1e-3);
                EXPECT_LT(glm::distance(r->pointsM.back(), to), 1e-3);
                ++reachable;
            }
        EXPECT_GT(reachable, 20);
        (void)unreachable;
    }
    // Walking ignores one-way streets, so it is never longer than driving.
    RouteOptions walk;
    walk.mode = TravelMode::Walk;
    auto car = shortestRoute(n, pos(n, nodeAt(kN - 1, 0)), pos(n, nodeAt(1, kN - 1)));
    auto foot = shortestRoute(n, pos(n, nodeAt(kN - 1, 0)), pos(n, nodeAt(1, kN - 1)), walk);
    ASSERT_TRUE(foot);
    if (car) {
        EXPECT_LE(foot->lengthM, car->lengthM + 1e-9);
    }
}

TEST(RouteTest, MidSegmentEndsAndOneWaySegments) {
    RoadNetwork n;
    n.nodesM = {{0, 0}, {100, 0}};
    NetworkRoad r;
    r.roadClass = 2, r.flags = pack::kRoadFlagOnewayForward, r.nodes = {0, 1};
    n.roads = {r};
    auto along = shortestRoute(n, {20, 5}, {70, -5});
    ASSERT_TRUE(along) << along.error().message;
    EXPECT_NEAR(along->lengthM, 50.0, 1e-9);
    EXPECT_NEAR(along->pointsM.front().x, 20.0, 1e-9);
    EXPECT_FALSE(shortestRoute(n, {70, 0}, {20, 0})) << "against the one-way";
    RouteOptions walk;
    walk.mode = TravelMode::Walk;
    EXPECT_TRUE(shortestRoute(n, {70, 0}, {20, 0}, walk));
}

TEST(RouteTest, BadEndsAreClearErrors) {
    const RoadNetwork n = grid();
    auto far = shortestRoute(n, {-700, 0}, {100, 100});
    ASSERT_FALSE(far);
    EXPECT_NE(far.error().message.find("route start is 700 m from the nearest usable road"),
              std::string::npos)
        << far.error().message;
    EXPECT_FALSE(shortestRoute(RoadNetwork{}, {0, 0}, {1, 1}));
    // Two separate streets farther apart than an end may move: no path, never a straight line.
    RoadNetwork split;
    split.nodesM = {{0, 0}, {100, 0}, {0, 1000}, {100, 1000}};
    NetworkRoad a, b;
    a.roadClass = b.roadClass = 1;
    a.nodes = {0, 1}, b.nodes = {2, 3};
    split.roads = {a, b};
    auto none = shortestRoute(split, {10, 0}, {10, 1000});
    ASSERT_FALSE(none);
    EXPECT_NE(none.error().message.find("no path"), std::string::npos);
}

TEST(RouteTest, RealStreetGridRoutesAreShortAndConnected) {
    auto data = prep::readOsm(LOAMAP_TEST_DATA_DIR "/osm/Helsinki.osm.pbf", {});
    ASSERT_TRUE(data) << data.error().message;
    auto built = prep::buildPackFromData(*data, {}, {});
    ASSERT_TRUE(built) << built.error().describe();
    const RoadNetwork &n = built->manifest.roads;
    // Ten deterministic pairs of car-road nodes at least 400 m apart.
    std::vector<std::uint32_t> carNodes;
    for (const NetworkRoad &r : n.roads)
        if (r.roadClass >= 1) carNodes.insert(carNodes.end(), r.nodes.begin(), r.nodes.end());
    ASSERT_GT(carNodes.size(), 100u);
    std::vector<double> ratios;
    std::uint64_t seed = 12345;
    auto next = [&] {
        seed = seed * 6364136223846793005ull + 1442695040888963407ull;
        return carNodes[(seed >> 33) % carNodes.size()];
    };
    for (int tries = 0; tries < 200 && ratios.size() < 10; ++tries) {
        const glm::dvec2 a = pos(n, next()), b = pos(n, next());
        if (glm::distance(a, b) < 400.0) continue;
        auto r = shortestRoute(n, a, b);
        if (!r) continue; // one-way islands at the extract's edge
        ratios.push_back(r->lengthM / glm::distance(a, b));
    }
    ASSERT_GE(ratios.size(), 8u);
    std::sort(ratios.begin(), ratios.end());
    EXPECT_GE(ratios.front(), 1.0 - 1e-9);
    EXPECT_LE(ratios[ratios.size() / 2], 1.6) << "median detour";
}
