// SPDX-License-Identifier: MIT
// The maneuvers of a route on the pack's road network (loamap/Route.h): the route's junctions
// with the network, the change of direction over a span on each side, forks and roundabouts.
#include <loamap/Planar.h>
#include <loamap/Route.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <optional>
#include <unordered_map>

namespace loamap {

namespace {

constexpr double kTurnDeg = 30.0, kSlightDeg = 55.0, kPlainDeg = 135.0, kSharpDeg = 170.0;
constexpr double kStraightForkDeg = 10.0; ///< at a fork, the branch within this goes straight on
constexpr double kNodeMatchM = 2.0;       ///< a route point this near a node is at it
constexpr double kRoadMatchM = 10.0;      ///< a route segment this near a road follows it
constexpr double kPi = 3.14159265358979323846;

glm::dvec2 nodeAt(const pack::RoadNetwork &n, std::uint32_t k) {
    return {double(n.nodesM[k][0]), double(n.nodesM[k][1])};
}

// The road ends at each node: which road, and the neighbouring node along it.
struct Arm {
    std::uint32_t road = 0, neighbour = 0;
    bool along = false; ///< the neighbour is the next node along the road
};

// Whether a car may leave the node by `arm` (one-way streets respected).
bool leaves(const pack::RoadNetwork &n, const Arm &arm) {
    const std::uint8_t f = n.roads[arm.road].flags;
    return arm.along ? !(f & pack::kRoadFlagOnewayBackward) : !(f & pack::kRoadFlagOnewayForward);
}

struct Network {
    const pack::RoadNetwork &n;
    std::vector<std::vector<Arm>> arms;
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells; // nodes by cell

    static constexpr double kCellM = 8.0;
    static std::uint64_t cellKey(std::int64_t x, std::int64_t y) {
        return (std::uint64_t(std::uint32_t(x)) << 32) | std::uint32_t(y);
    }

    explicit Network(const pack::RoadNetwork &network) : n(network), arms(network.nodesM.size()) {
        for (std::uint32_t r = 0; r < n.roads.size(); ++r) {
            const auto &nodes = n.roads[r].nodes;
            for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
                if (nodes[i] >= arms.size() || nodes[i + 1] >= arms.size()) continue;
                arms[nodes[i]].push_back({r, nodes[i + 1], true});
                arms[nodes[i + 1]].push_back({r, nodes[i], false});
            }
        }
        for (std::uint32_t k = 0; k < n.nodesM.size(); ++k)
            cells[cellKey(std::int64_t(std::floor(n.nodesM[k][0] / kCellM)),
                          std::int64_t(std::floor(n.nodesM[k][1] / kCellM)))]
                .push_back(k);
    }

    // The node at `p`: of those within kNodeMatchM, one joined to `previous` (nodes of
    // crossing roads that share no junction may coincide: a bridge), else the nearest.
    std::optional<std::uint32_t> nodeNear(glm::dvec2 p,
                                          std::optional<std::uint32_t> previous) const {
        std::optional<std::uint32_t> best;
        double bestD = kNodeMatchM;
        bool joined = false;
        const auto cx = std::int64_t(std::floor(p.x / kCellM)),
                   cy = std::int64_t(std::floor(p.y / kCellM));
        for (std::int64_t dx = -1; dx <= 1; ++dx)
            for (std::int64_t dy = -1; dy <= 1; ++dy)
                if (auto it = cells.find(cellKey(cx + dx, cy + dy)); it != cells.end())
                    for (const std::uint32_t k : it->second) {
                        const double d = glm::distance(p, nodeAt(n, k));
                        if (d > kNodeMatchM) continue;
                        const bool j = previous && std::any_of(arms[k].begin(), arms[k].end(),
                                                               [&](const Arm &a) {
                                                                   return a.neighbour == *previous;
                                                               });
                        if ((j && !joined) || (j == joined && d < bestD))
                            best = k, bestD = d, joined = j;
                    }
        return best;
    }

    // The road route segment a-b follows: the arm joining their nodes, else the road nearest
    // to its middle.
    std::optional<std::uint32_t> roadAlong(std::optional<std::uint32_t> na,
                                           std::optional<std::uint32_t> nb, glm::dvec2 a,
                                           glm::dvec2 b) const {
        if (na && nb)
            for (const Arm &arm : arms[*na])
                if (arm.neighbour == *nb) return arm.road;
        const glm::dvec2 mid = 0.5 * (a + b);
        if (segmentCells.empty()) indexSegments();
        std::optional<std::uint32_t> best;
        double bestD = kRoadMatchM;
        const auto it = segmentCells.find(cellKey(std::int64_t(std::floor(mid.x / kSegmentCellM)),
                                                  std::int64_t(std::floor(mid.y / kSegmentCellM))));
        if (it == segmentCells.end()) return best;
        for (const auto &[r, i] : it->second) {
            const auto &nodes = n.roads[r].nodes;
            if (const double d =
                    planar::segmentDistance(mid, nodeAt(n, nodes[i]), nodeAt(n, nodes[i + 1]));
                d < bestD || (d == bestD && best && r < *best))
                best = r, bestD = d;
        }
        return best;
    }

  private:
    // Road segments by cell, each in every cell its box grown by kRoadMatchM meets: made on the
    // first route point that is no node (a route from GeoJSON).
    static constexpr double kSegmentCellM = 64.0;
    mutable std::unordered_map<std::uint64_t, std::vector<std::pair<std::uint32_t, std::uint32_t>>>
        segmentCells;
    void indexSegments() const {
        for (std::uint32_t r = 0; r < n.roads.size(); ++r) {
            const auto &nodes = n.roads[r].nodes;
            for (std::uint32_t i = 0; i + 1 < nodes.size(); ++i) {
                const glm::dvec2 a = nodeAt(n, nodes[i]), b = nodeAt(n, nodes[i + 1]);
                const auto lo = [&](double v) {
                    return std::int64_t(std::floor((v - kRoadMatchM) / kSegmentCellM));
                };
                const auto hi = [&](double v) {
                    return std::int64_t(std::floor((v + kRoadMatchM) / kSegmentCellM));
                };
                for (std::int64_t x = lo(std::min(a.x, b.x)); x <= hi(std::max(a.x, b.x)); ++x)
                    for (std::int64_t y = lo(std::min(a.y, b.y)); y <= hi(std::max(a.y, b.y)); ++y)
                        segmentCells[cellKey(x, y)].emplace_back(r, i);
            }
        }
    }
};

// Distances along the polyline, and the point at a distance (clamped to its ends).
struct Along {
    std::span<const glm::dvec2> p;
    std::vector<double> at; // at[i]: distance of p[i] from p[0]

    explicit Along(std::span<const glm::dvec2> points) : p(points), at(points.size(), 0.0) {
        for (std::size_t i = 1; i < p.size(); ++i)
            at[i] = at[i - 1] + glm::distance(p[i - 1], p[i]);
    }
    glm::dvec2 pointAt(double d) const {
        if (d <= 0.0) return p.front();
        if (d >= at.back()) return p.back();
        const std::size_t i = std::size_t(std::upper_bound(at.begin(), at.end(), d) - at.begin());
        const double len = at[i] - at[i - 1];
        return len > 0.0 ? p[i - 1] + (p[i] - p[i - 1]) * ((d - at[i - 1]) / len) : p[i];
    }
};

double signedAngleDeg(glm::dvec2 from, glm::dvec2 to) {
    return std::atan2(from.x * to.y - from.y * to.x, glm::dot(from, to)) * 180.0 / kPi;
}

ManeuverModifier turnModifier(double deg) {
    const double a = std::abs(deg);
    const bool left = deg > 0.0;
    if (a > kSharpDeg) return ManeuverModifier::UTurn;
    if (a > kPlainDeg) return left ? ManeuverModifier::SharpLeft : ManeuverModifier::SharpRight;
    if (a > kSlightDeg) return left ? ManeuverModifier::Left : ManeuverModifier::Right;
    return left ? ManeuverModifier::SlightLeft : ManeuverModifier::SlightRight;
}

std::string streetOf(const pack::RoadNetwork &n, std::optional<std::uint32_t> road) {
    if (!road) return {};
    const pack::NetworkRoad &r = n.roads[*road];
    return r.name.empty() ? r.ref : r.name;
}

bool roundabout(const pack::RoadNetwork &n, std::optional<std::uint32_t> road) {
    return road && (n.roads[*road].flags & pack::kRoadFlagRoundabout);
}

} // namespace

std::vector<Maneuver> routeManeuvers(const pack::RoadNetwork &n,
                                     std::span<const glm::dvec2> points) {
    std::vector<Maneuver> out;
    if (points.size() < 2) return out;
    const Network net(n);
    const Along along(points);
    std::vector<std::optional<std::uint32_t>> node(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        node[i] = net.nodeNear(points[i], i > 0 ? node[i - 1] : std::nullopt);
    std::vector<std::optional<std::uint32_t>> road(points.size() - 1); // of segment i, i + 1
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
        if (glm::distance(points[i], points[i + 1]) > 0.0)
            road[i] = net.roadAlong(node[i], node[i + 1], points[i], points[i + 1]);
        else if (i > 0)
            road[i] = road[i - 1];

    auto add = [&](ManeuverType type, ManeuverModifier modifier, std::size_t i, double turnDeg,
                   std::optional<std::uint32_t> onto) {
        Maneuver m;
        m.type = type, m.modifier = modifier, m.point = i, m.pointM = points[i];
        m.turnDeg = turnDeg;
        m.street = streetOf(n, onto);
        m.distanceM = out.empty() ? 0.0 : along.at[i] - along.at[out.back().point];
        out.push_back(std::move(m));
    };
    add(ManeuverType::Depart, ManeuverModifier::None, 0, 0.0, road[0]);

    constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
    std::size_t entered = kNone; // the open roundabout's maneuver
    for (std::size_t i = 1; i + 1 < points.size(); ++i) {
        if (!node[i] || net.arms[*node[i]].size() < 3) continue; // not a junction
        const glm::dvec2 p = points[i];
        const glm::dvec2 in = p - along.pointAt(along.at[i] - kManeuverSpanM);
        const glm::dvec2 outDir = along.pointAt(along.at[i] + kManeuverSpanM) - p;
        if (glm::dot(in, in) <= 0.0 || glm::dot(outDir, outDir) <= 0.0) continue;
        const double turn = signedAngleDeg(in, outDir);
        const bool fromRing = roundabout(n, road[i - 1]), ontoRing = roundabout(n, road[i]);
        if (ontoRing && !fromRing) { // entering: one maneuver, its exit counted on the way
            add(ManeuverType::Roundabout, ManeuverModifier::None, i, turn, road[i]);
            out.back().exit = 0;
            entered = out.size() - 1;
            continue;
        }
        if (fromRing) {
            bool exitHere = false; // a road other than the ring's leaves here
            for (const Arm &arm : net.arms[*node[i]])
                exitHere = exitHere || (!roundabout(n, arm.road) && leaves(n, arm));
            if (entered != kNone && exitHere) ++out[entered].exit;
            if (!ontoRing && entered == kNone) // leaving a ring the route started on
                add(ManeuverType::Turn, turnModifier(turn), i, turn, road[i]);
            if (!ontoRing &&
                entered != kNone) { // leaving: the maneuver names the road it leaves by
                Maneuver &m = out[entered];
                m.street = streetOf(n, road[i]);
                m.turnDeg = signedAngleDeg(
                    points[m.point] - along.pointAt(along.at[m.point] - kManeuverSpanM), outDir);
                entered = kNone;
            }
            continue;
        }
        if (out.size() > 1 && along.at[i] - along.at[out.back().point] < kManeuverSpanM)
            continue; // within the span of the previous maneuver: part of it
        if (std::abs(turn) > kTurnDeg) {
            add(ManeuverType::Turn, turnModifier(turn), i, turn, road[i]);
            continue;
        }
        // A fork: another branch (not the way in) also goes on within kTurnDeg.
        const double inHeading = std::atan2(in.y, in.x);
        std::optional<double> other;
        for (const Arm &arm : net.arms[*node[i]]) {
            // Not the way in, nor the way taken (by node, or by road where the route's next
            // point is no node: a route from GeoJSON).
            const bool back = node[i - 1] ? arm.neighbour == *node[i - 1]
                                          : road[i - 1] && arm.road == *road[i - 1];
            const bool taken =
                node[i + 1] ? arm.neighbour == *node[i + 1] : road[i] && arm.road == *road[i];
            if (back || taken || !leaves(n, arm)) continue;
            const pack::NetworkRoad &r = n.roads[arm.road];
            if (road[i] && n.roads[*road[i]].roadClass >= 1 && r.roadClass < 1) continue;
            const glm::dvec2 d = nodeAt(n, arm.neighbour) - p;
            if (glm::dot(d, d) <= 0.0) continue;
            double a = (std::atan2(d.y, d.x) - inHeading) * 180.0 / kPi;
            a = std::remainder(a, 360.0);
            if (std::abs(a) <= kTurnDeg && (!other || std::abs(a - turn) < std::abs(*other - turn)))
                other = a;
        }
        if (!other) continue; // straight through
        const ManeuverModifier m =
            std::abs(turn) <= kStraightForkDeg && std::abs(*other) > kStraightForkDeg
                ? ManeuverModifier::Straight
            : turn < *other ? ManeuverModifier::SlightRight
                            : ManeuverModifier::SlightLeft;
        add(ManeuverType::Turn, m, i, turn, road[i]);
    }
    add(ManeuverType::Arrive, ManeuverModifier::None, points.size() - 1, 0.0, road.back());
    return out;
}

const char *maneuverTypeName(ManeuverType t) {
    static constexpr const char *kNames[] = {"depart", "turn", "roundabout", "arrive"};
    const auto i = std::size_t(t);
    return i < std::size(kNames) ? kNames[i] : "turn";
}

const char *maneuverModifierName(ManeuverModifier m) {
    static constexpr const char *kNames[] = {"",      "straight",    "slight left",
                                             "left",  "sharp left",  "slight right",
                                             "right", "sharp right", "uturn"};
    const auto i = std::size_t(m);
    return i < std::size(kNames) ? kNames[i] : "";
}

} // namespace loamap
