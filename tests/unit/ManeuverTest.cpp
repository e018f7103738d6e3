// SPDX-License-Identifier: MIT
// Maneuvers along routes: known turns, forks, bends and a roundabout on synthetic networks;
// ends snapped to the network's main part past a one-way stub; and every bundled city's
// routes, whose turns of more than 30 deg at junctions are maneuvers and straight crossings not.
#include "io/Readers.h"
#include "model/model.h"
#include "pipeline/pipeline.h"

#include <loamap/Route.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

using namespace loamap;
using pack::NetworkRoad;
using pack::RoadNetwork;

namespace {

struct Builder {
    RoadNetwork n;
    std::uint32_t node(double x, double y) {
        n.nodesM.push_back({float(x), float(y)});
        return std::uint32_t(n.nodesM.size() - 1);
    }
    NetworkRoad &road(std::vector<std::uint32_t> nodes, std::string name = {},
                      std::uint8_t flags = 0) {
        NetworkRoad r;
        r.osmId = std::int64_t(n.roads.size() + 1);
        r.roadClass = 2;
        r.flags = flags;
        r.name = std::move(name);
        r.nodes = std::move(nodes);
        n.roads.push_back(std::move(r));
        return n.roads.back();
    }
    glm::dvec2 at(std::uint32_t k) const { return {n.nodesM[k][0], n.nodesM[k][1]}; }
    std::vector<glm::dvec2> path(std::initializer_list<std::uint32_t> nodes) const {
        std::vector<glm::dvec2> p;
        for (const std::uint32_t k : nodes)
            p.push_back(at(k));
        return p;
    }
};

// Junctions in an ideal grid: a kN x kN lattice of two-way streets, 100 m apart, each street
// named by its row or column.
constexpr int kN = 5;
Builder lattice(std::vector<std::vector<std::uint32_t>> &id) {
    Builder b;
    id.assign(kN, std::vector<std::uint32_t>(kN));
    for (int i = 0; i < kN; ++i)
        for (int j = 0; j < kN; ++j)
            id[i][j] = b.node(100.0 * i, 100.0 * j);
    for (int i = 0; i < kN; ++i)
        for (int j = 0; j + 1 < kN; ++j) {
            b.road({id[i][j], id[i][j + 1]}, "Column " + std::to_string(i));
            b.road({id[j][i], id[j + 1][i]}, "Row " + std::to_string(i));
        }
    return b;
}

std::vector<ManeuverType> types(const std::vector<Maneuver> &m) {
    std::vector<ManeuverType> t;
    for (const Maneuver &x : m)
        t.push_back(x.type);
    return t;
}

// A junction with arms every `step` degrees around (0, 0), 60 m long; the way in from the west.
struct Star {
    Builder b;
    std::uint32_t centre = 0, west = 0;
    std::map<int, std::uint32_t> arm; // by angle (deg, left positive from straight on)
    explicit Star(std::initializer_list<int> angles) {
        centre = b.node(0, 0);
        west = b.node(-60, 0);
        b.road({west, centre}, "In");
        for (const int a : angles) {
            const double r = a * std::numbers::pi / 180.0;
            arm[a] = b.node(60 * std::cos(r), 60 * std::sin(r));
            b.road({centre, arm[a]}, "Arm " + std::to_string(a));
        }
    }
};

} // namespace

TEST(ManeuverTest, AGridRouteTurnsWhereItTurnsAndNotAtCrossings) {
    std::vector<std::vector<std::uint32_t>> id;
    Builder b = lattice(id);
    // East along row 0 to column 3, north to row 3, west to column 1.
    const auto p = b.path(
        {id[0][0], id[1][0], id[2][0], id[3][0], id[3][1], id[3][2], id[3][3], id[2][3], id[1][3]});
    const auto m = routeManeuvers(b.n, p);
    ASSERT_EQ(types(m), (std::vector<ManeuverType>{ManeuverType::Depart, ManeuverType::Turn,
                                                   ManeuverType::Turn, ManeuverType::Arrive}));
    EXPECT_EQ(m[0].street, "Row 0");
    EXPECT_EQ(m[1].modifier, ManeuverModifier::Left);
    EXPECT_EQ(m[1].point, 3u);
    EXPECT_EQ(m[1].street, "Column 3");
    EXPECT_NEAR(m[1].turnDeg, 90.0, 1e-6);
    EXPECT_NEAR(m[1].distanceM, 300.0, 1e-6);
    EXPECT_EQ(m[2].modifier, ManeuverModifier::Left);
    EXPECT_EQ(m[2].street, "Row 3");
    EXPECT_NEAR(m[3].distanceM, 200.0, 1e-6);
    double sum = 0.0;
    for (const Maneuver &x : m)
        sum += x.distanceM;
    EXPECT_NEAR(sum, polylineLength(p), 1e-6);
    // The same route the other way: right turns.
    std::vector<glm::dvec2> back(p.rbegin(), p.rend());
    const auto r = routeManeuvers(b.n, back);
    ASSERT_EQ(r.size(), 4u);
    EXPECT_EQ(r[1].modifier, ManeuverModifier::Right);
    EXPECT_EQ(r[2].modifier, ManeuverModifier::Right);
}

TEST(ManeuverTest, ARouteFromElsewhereWithPointsBetweenTheNodesGetsTheSameManeuvers) {
    // An external router's geometry: the lattice route densified (points that are no nodes,
    // half a metre off the centrelines), its junctions within a metre of the nodes.
    std::vector<std::vector<std::uint32_t>> id;
    Builder b = lattice(id);
    const auto nodes = b.path(
        {id[0][0], id[1][0], id[2][0], id[3][0], id[3][1], id[3][2], id[3][3], id[2][3], id[1][3]});
    std::vector<glm::dvec2> p;
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
        for (int k = 0; k < 4; ++k)
            p.push_back(nodes[i] + (nodes[i + 1] - nodes[i]) * (k / 4.0) +
                        glm::dvec2(k == 0 ? 0.7 : 0.5, k == 0 ? -0.7 : 0.5));
    p.push_back(nodes.back());
    const auto m = routeManeuvers(b.n, p);
    ASSERT_EQ(types(m), (std::vector<ManeuverType>{ManeuverType::Depart, ManeuverType::Turn,
                                                   ManeuverType::Turn, ManeuverType::Arrive}));
    EXPECT_EQ(m[0].street, "Row 0");
    EXPECT_EQ(m[1].street, "Column 3");
    EXPECT_EQ(m[1].modifier, ManeuverModifier::Left);
    EXPECT_EQ(m[2].street, "Row 3");
}

TEST(ManeuverTest, ModifiersFollowTheAngle) {
    const std::vector<std::pair<int, ManeuverModifier>> cases = {
        {40, ManeuverModifier::SlightLeft}, {90, ManeuverModifier::Left},
        {150, ManeuverModifier::SharpLeft}, {-40, ManeuverModifier::SlightRight},
        {-90, ManeuverModifier::Right},     {-150, ManeuverModifier::SharpRight},
        {178, ManeuverModifier::UTurn}};
    for (const auto &[angle, want] : cases) {
        Star s({angle, angle > 0 ? -90 : 90}); // one other arm: a junction of three
        const auto m = routeManeuvers(s.b.n, s.b.path({s.west, s.centre, s.arm[angle]}));
        ASSERT_EQ(m.size(), 3u) << angle;
        EXPECT_EQ(m[1].modifier, want) << angle;
        EXPECT_EQ(m[1].street, "Arm " + std::to_string(angle));
    }
}

TEST(ManeuverTest, ForksAreManeuversAndStraightCrossingsAreNot) {
    {
        Star s({15, -15}); // a Y: both branches go on
        auto m = routeManeuvers(s.b.n, s.b.path({s.west, s.centre, s.arm[15]}));
        ASSERT_EQ(m.size(), 3u);
        EXPECT_EQ(m[1].modifier, ManeuverModifier::SlightLeft);
        m = routeManeuvers(s.b.n, s.b.path({s.west, s.centre, s.arm[-15]}));
        ASSERT_EQ(m.size(), 3u);
        EXPECT_EQ(m[1].modifier, ManeuverModifier::SlightRight);
    }
    {
        Star s({0, -25}); // straight on past a branch bearing off
        const auto m = routeManeuvers(s.b.n, s.b.path({s.west, s.centre, s.arm[0]}));
        ASSERT_EQ(m.size(), 3u);
        EXPECT_EQ(m[1].modifier, ManeuverModifier::Straight);
    }
    {
        Star s({0, 90, -90}); // a crossing
        const auto m = routeManeuvers(s.b.n, s.b.path({s.west, s.centre, s.arm[0]}));
        EXPECT_EQ(m.size(), 2u) << "straight through a crossing is no maneuver";
    }
}

TEST(ManeuverTest, AWaysBendAtTheJunctionIsNoTurn) {
    // Straight on overall, but the last metres before the junction bend by 35 deg and the
    // first after it by -35 deg (an OSM way drawn into a junction): no maneuver.
    Builder b;
    const std::uint32_t a = b.node(0, 0), k1 = b.node(96, 0), j = b.node(100, 2.8),
                        k2 = b.node(104, 0), c = b.node(200, 0), side = b.node(100, 80);
    b.road({a, k1, j}, "Main");
    b.road({j, k2, c}, "Main");
    b.road({j, side}, "Side");
    const auto m = routeManeuvers(b.n, b.path({a, k1, j, k2, c}));
    EXPECT_EQ(m.size(), 2u) << "a bend over single segments is not a turn";
    // While the side road is a turn.
    const auto t = routeManeuvers(b.n, b.path({a, k1, j, side}));
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[1].modifier, ManeuverModifier::Left);
}

TEST(ManeuverTest, ARoundaboutIsOneManeuverWithItsExit) {
    // A one-way ring of 8 nodes (counter-clockwise, radius 20 m), spokes east, north, west and
    // south; in from the east, out to the west: the second exit.
    Builder b;
    std::vector<std::uint32_t> ring;
    for (int k = 0; k < 8; ++k)
        ring.push_back(b.node(20 * std::cos(k * std::numbers::pi / 4),
                              20 * std::sin(k * std::numbers::pi / 4)));
    std::vector<std::uint32_t> loop = ring;
    loop.push_back(ring[0]);
    b.road(loop, "Ring", pack::kRoadFlagOnewayForward | pack::kRoadFlagRoundabout);
    const char *names[4] = {"East", "North", "West", "South"};
    std::uint32_t spoke[4];
    for (int s = 0; s < 4; ++s) {
        const double r = s * std::numbers::pi / 2;
        spoke[s] = b.node(120 * std::cos(r), 120 * std::sin(r));
        b.road({ring[std::size_t(2 * s)], spoke[s]}, names[s]);
    }
    const auto p = b.path({spoke[0], ring[0], ring[1], ring[2], ring[3], ring[4], spoke[2]});
    const auto m = routeManeuvers(b.n, p);
    ASSERT_EQ(types(m), (std::vector<ManeuverType>{ManeuverType::Depart, ManeuverType::Roundabout,
                                                   ManeuverType::Arrive}));
    EXPECT_EQ(m[1].exit, 2u);
    EXPECT_EQ(m[1].street, "West");
    EXPECT_EQ(std::string(maneuverTypeName(m[1].type)), "roundabout");
}

TEST(ManeuverTest, AnEndBesideAOneWayStubSnapsToTheConnectedNetwork) {
    std::vector<std::vector<std::uint32_t>> id;
    Builder b = lattice(id);
    // A one-way stub out of the grid's corner node (1, 0) to the south, cut off by the extent:
    // a route from beside it cannot leave it.
    const std::uint32_t end = b.node(100, -70);
    b.road({id[1][0], b.node(100, -35), end}, "Stub", pack::kRoadFlagOnewayForward);
    const glm::dvec2 from(101.0, -60.0), to(300.0, 300.0);
    auto r = shortestRoute(b.n, from, to);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_NEAR(r->snapM[0], glm::distance(from, glm::dvec2(100.0, 0.0)), 1.5)
        << "snapped to the grid, not to the stub";
    EXPECT_LT(r->snapM[1], 1e-6);
    EXPECT_EQ(r->maneuvers.front().type, ManeuverType::Depart);
    EXPECT_EQ(r->maneuvers.back().type, ManeuverType::Arrive);
    // On foot the stub is two-way, part of the network: the walk starts on it.
    RouteOptions walk;
    walk.mode = TravelMode::Walk;
    auto w = shortestRoute(b.n, from, to, walk);
    ASSERT_TRUE(w) << w.error().message;
    EXPECT_NEAR(w->snapM[0], 1.0, 1e-3);
}

namespace {

// Each junction of `n` (a node of three or more road ends) where a route point lies.
std::map<std::uint32_t, int> junctionDegrees(const RoadNetwork &n) {
    std::map<std::uint32_t, int> d;
    for (const NetworkRoad &r : n.roads)
        for (std::size_t i = 0; i + 1 < r.nodes.size(); ++i)
            ++d[r.nodes[i]], ++d[r.nodes[i + 1]];
    return d;
}

// Whether `mode` can travel from node a to node b (breadth first, written out independently).
bool reaches(const RoadNetwork &n, TravelMode mode, std::uint32_t a, std::uint32_t b) {
    std::vector<std::vector<std::uint32_t>> next(n.nodesM.size());
    const bool car = mode == TravelMode::Car;
    for (const NetworkRoad &r : n.roads) {
        if (car && r.roadClass < 1) continue;
        for (std::size_t i = 0; i + 1 < r.nodes.size(); ++i) {
            if (!car || !(r.flags & pack::kRoadFlagOnewayBackward))
                next[r.nodes[i]].push_back(r.nodes[i + 1]);
            if (!car || !(r.flags & pack::kRoadFlagOnewayForward))
                next[r.nodes[i + 1]].push_back(r.nodes[i]);
        }
    }
    std::vector<bool> seen(n.nodesM.size(), false);
    std::vector<std::uint32_t> queue{a};
    seen[a] = true;
    for (std::size_t q = 0; q < queue.size(); ++q)
        for (const std::uint32_t k : next[queue[q]])
            if (!seen[k]) seen[k] = true, queue.push_back(k);
    return seen[b];
}

void checkCity(const std::string &path) {
    SCOPED_TRACE(path);
    auto data = prep::readSource(path, {});
    ASSERT_TRUE(data) << data.error().message;
    auto built = prep::buildPackFromData(*data, {}, {});
    ASSERT_TRUE(built) << built.error().describe();
    const RoadNetwork &n = built->manifest.roads;
    if (n.empty()) GTEST_SKIP() << "no road network";
    const auto degree = junctionDegrees(n);
    std::set<std::uint32_t> onRing;
    for (const NetworkRoad &r : n.roads)
        if (r.flags & pack::kRoadFlagRoundabout) onRing.insert(r.nodes.begin(), r.nodes.end());
    std::vector<std::uint32_t> corners; // street corners: junctions of car roads
    for (const auto &[k, d] : degree)
        if (d >= 3) corners.push_back(k);
    ASSERT_GT(corners.size(), 20u);
    std::uint64_t seed = 99;
    auto pick = [&] {
        seed = seed * 6364136223846793005ull + 1442695040888963407ull;
        return corners[(seed >> 33) % corners.size()];
    };
    int routes = 0, connected = 0, turns = 0;
    for (int i = 0; i < 12; ++i) {
        const std::uint32_t ka = pick(), kb = pick();
        const glm::dvec2 a(n.nodesM[ka][0], n.nodesM[ka][1]), b(n.nodesM[kb][0], n.nodesM[kb][1]);
        for (const TravelMode mode : {TravelMode::Car, TravelMode::Walk}) {
            RouteOptions o;
            o.mode = mode;
            auto r = shortestRoute(n, a, b, o);
            const bool joined = reaches(n, mode, ka, kb);
            connected += joined;
            if (joined) {
                ASSERT_TRUE(r) << "corner to corner: " << r.error().message;
                EXPECT_LT(r->snapM[0] + r->snapM[1], 1e-3) << "the corners themselves";
            }
            if (!r) continue;
            ++routes;
            EXPECT_LE(r->snapM[0], 300.0);
            EXPECT_LE(r->snapM[1], 300.0);
            const auto &m = r->maneuvers;
            ASSERT_GE(m.size(), 2u);
            EXPECT_EQ(m.front().type, ManeuverType::Depart);
            EXPECT_EQ(m.back().type, ManeuverType::Arrive);
            double sum = 0.0;
            for (const Maneuver &x : m)
                sum += x.distanceM;
            EXPECT_NEAR(sum, r->lengthM, 1e-3 * r->lengthM + 1e-6);
            // Independently: the direction change over kManeuverSpanM at each junction the
            // route passes; a clear turn is a maneuver unless it merges into the one before.
            const auto &p = r->pointsM;
            std::vector<double> at(p.size(), 0.0);
            for (std::size_t k = 1; k < p.size(); ++k)
                at[k] = at[k - 1] + glm::distance(p[k - 1], p[k]);
            auto pointAt = [&](double d) {
                d = std::clamp(d, 0.0, at.back());
                std::size_t k = 1;
                while (k + 1 < p.size() && at[k] < d)
                    ++k;
                const double len = at[k] - at[k - 1];
                return len > 0 ? p[k - 1] + (p[k] - p[k - 1]) * ((d - at[k - 1]) / len) : p[k];
            };
            std::map<std::size_t, const Maneuver *> byPoint;
            for (const Maneuver &x : m)
                byPoint[x.point] = &x;
            for (std::size_t k = 1; k + 1 < p.size(); ++k) {
                const glm::dvec2 in = p[k] - pointAt(at[k] - kManeuverSpanM),
                                 out = pointAt(at[k] + kManeuverSpanM) - p[k];
                const double deg = std::atan2(in.x * out.y - in.y * out.x, glm::dot(in, out)) *
                                   180 / std::numbers::pi;
                if (glm::dot(in, in) <= 0.0 || glm::dot(out, out) <= 0.0) continue;
                bool nearPrevious = false, junction = false;
                for (const auto &[q, x] : byPoint)
                    if (q < k && at[k] - at[q] < kManeuverSpanM && x->type != ManeuverType::Depart)
                        nearPrevious = true;
                // A junction: one node there, of three road ends or more, on no roundabout
                // (nodes of roads that cross without a junction may coincide: skipped).
                int here = 0;
                for (std::uint32_t node = 0; node < n.nodesM.size(); ++node)
                    if (glm::distance(p[k], glm::dvec2(n.nodesM[node][0], n.nodesM[node][1])) <
                        0.5) {
                        ++here;
                        junction =
                            degree.count(node) && degree.at(node) >= 3 && !onRing.count(node);
                    }
                junction = junction && here == 1;
                const bool ring = std::any_of(m.begin(), m.end(), [](const Maneuver &x) {
                    return x.type == ManeuverType::Roundabout;
                });
                if (!junction || nearPrevious || ring) continue;
                if (std::abs(deg) > 31.0) {
                    EXPECT_TRUE(byPoint.count(k))
                        << "a turn of " << deg << " deg is missing at point " << k << " of "
                        << p.size() << " (" << p[k].x << ", " << p[k].y << "), "
                        << (mode == TravelMode::Car ? "car" : "walk") << [&] {
                               std::ostringstream t;
                               for (const Maneuver &x : m)
                                   t << " " << x.point << ":" << maneuverTypeName(x.type) << "/"
                                     << maneuverModifierName(x.modifier);
                               for (std::size_t q = k - 3; q < p.size(); ++q)
                                   t << " (" << p[q].x << "," << p[q].y << ")";
                               return t.str();
                           }();
                    ++turns;
                }
                if (byPoint.count(k) && std::abs(deg) <= 29.0) {
                    EXPECT_NE(byPoint[k]->modifier, ManeuverModifier::Left)
                        << "a near-straight junction is at most a fork";
                }
            }
        }
    }
    EXPECT_GE(connected, 12) << "most corners are in the connected network";
    EXPECT_GE(routes, connected);
    EXPECT_GT(turns, 0);
}

} // namespace

TEST(ManeuverTest, EveryBundledCitysCornerToCornerRoutesTurnWhereTheyTurn) {
    checkCity(LOAMAP_TEST_DATA_DIR "/osm/monaco-latest.osm.pbf");
    checkCity(LOAMAP_TEST_DATA_DIR "/osm/monaco.osm.pbf");
    checkCity(LOAMAP_TEST_DATA_DIR "/osm/Helsinki.osm.pbf");
}
