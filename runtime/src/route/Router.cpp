// SPDX-License-Identifier: MIT
#include <loamap/Planar.h>
#include <loamap/Route.h>

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <string>

namespace loamap {

namespace {

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                                    boost::property<boost::edge_weight_t, double>>;

// Each end tries the nearest roads in turn (those within kSlackM of the nearest): the very
// nearest may be a piece cut off by the extent, or a one-way stub that leads nowhere. Not
// farther: a route must end where it was asked to, not at some reachable road 300 m away.
constexpr std::size_t kCandidates = 8;
constexpr double kSlackM = 25.0;

bool usable(const pack::NetworkRoad &r, TravelMode mode) {
    return mode == TravelMode::Walk || r.roadClass >= 1;
}

glm::dvec2 at(const pack::RoadNetwork &n, std::uint32_t k) {
    return {double(n.nodesM[k][0]), double(n.nodesM[k][1])};
}

// A point on a usable road's segment: segment i joins nodes[i] and nodes[i + 1].
struct Snap {
    std::size_t road = 0, segment = 0;
    double t = 0.0; // 0 at nodes[i] .. 1 at nodes[i + 1]
    glm::dvec2 point{0.0};
    double distanceM = std::numeric_limits<double>::infinity();
};

// The nearest point of each usable road to `p`, nearest roads first, within `maxM`.
std::vector<Snap> candidates(const pack::RoadNetwork &n, glm::dvec2 p, TravelMode mode, double maxM,
                             double *nearestM) {
    std::vector<Snap> best;
    *nearestM = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < n.roads.size(); ++r) {
        const pack::NetworkRoad &road = n.roads[r];
        if (!usable(road, mode)) continue;
        Snap s;
        for (std::size_t i = 0; i + 1 < road.nodes.size(); ++i) {
            const glm::dvec2 a = at(n, road.nodes[i]), b = at(n, road.nodes[i + 1]);
            const planar::SegmentPoint q = planar::nearestOnSegment(p, a, b);
            if (q.distance < s.distanceM) s = {r, i, q.t, q.point, q.distance};
        }
        *nearestM = std::min(*nearestM, s.distanceM);
        if (s.distanceM <= maxM) best.push_back(s);
    }
    std::erase_if(best, [&](const Snap &s) { return s.distanceM > *nearestM + kSlackM; });
    std::sort(best.begin(), best.end(),
              [](const Snap &a, const Snap &b) { return a.distanceM < b.distanceM; });
    if (best.size() > kCandidates) best.resize(kCandidates);
    return best;
}

std::string metres(double m) { return std::to_string(long(std::lround(m))) + " m"; }

} // namespace

Result<Route> shortestRoute(const pack::RoadNetwork &n, glm::dvec2 fromM, glm::dvec2 toM,
                            const RouteOptions &o) {
    if (n.empty()) return fail(ErrorCode::InvalidArgument, "the pack has no road network");
    double nearest[2];
    const std::vector<Snap> ends[2] = {candidates(n, fromM, o.mode, o.maxSnapM, &nearest[0]),
                                       candidates(n, toM, o.mode, o.maxSnapM, &nearest[1])};
    for (int e = 0; e < 2; ++e)
        if (ends[e].empty())
            return fail(ErrorCode::InvalidArgument,
                        std::string(e == 0 ? "route start" : "route end") + " is " +
                            (std::isfinite(nearest[e]) ? metres(nearest[e])
                                                       : std::string("arbitrarily far")) +
                            " from the nearest usable road (limit " + metres(o.maxSnapM) + ")");
    const bool car = o.mode == TravelMode::Car;
    const std::size_t nodes = n.nodesM.size();
    for (const Snap &start : ends[0]) {
        // Vertices: the nodes, the start, then the end's candidates; each virtual point
        // splits its segment (several on one segment are chained in order along it).
        std::vector<const Snap *> virtuals = {&start};
        for (const Snap &goal : ends[1])
            virtuals.push_back(&goal);
        std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> onSegment;
        for (std::size_t v = 0; v < virtuals.size(); ++v)
            onSegment[{virtuals[v]->road, virtuals[v]->segment}].push_back(v);
        Graph g(nodes + virtuals.size());
        auto edge = [&](std::size_t a, std::size_t b, double w) { boost::add_edge(a, b, w, g); };
        for (std::size_t r = 0; r < n.roads.size(); ++r) {
            const pack::NetworkRoad &road = n.roads[r];
            if (!usable(road, o.mode)) continue;
            const bool forward = !car || !(road.flags & pack::kRoadFlagOnewayBackward);
            const bool backward = !car || !(road.flags & pack::kRoadFlagOnewayForward);
            for (std::size_t i = 0; i + 1 < road.nodes.size(); ++i) {
                const std::uint32_t a = road.nodes[i], b = road.nodes[i + 1];
                const double w = glm::distance(at(n, a), at(n, b));
                // The chain a, virtual points by t, b.
                std::vector<std::pair<double, std::size_t>> chain = {{0.0, a}};
                if (auto it = onSegment.find({r, i}); it != onSegment.end())
                    for (std::size_t v : it->second)
                        chain.push_back({virtuals[v]->t, nodes + v});
                chain.push_back({1.0, b});
                std::stable_sort(chain.begin() + 1, chain.end() - 1);
                for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
                    const double part = (chain[k + 1].first - chain[k].first) * w;
                    if (forward) edge(chain[k].second, chain[k + 1].second, part);
                    if (backward) edge(chain[k + 1].second, chain[k].second, part);
                    // A virtual point on a node is at that node, whatever the direction.
                    if (part < 0.01)
                        edge(chain[k + 1].second, chain[k].second, part),
                            edge(chain[k].second, chain[k + 1].second, part);
                }
            }
        }
        std::vector<std::size_t> previous(boost::num_vertices(g));
        std::vector<double> distance(boost::num_vertices(g));
        const auto index = boost::get(boost::vertex_index, g);
        boost::dijkstra_shortest_paths(
            g, nodes,
            boost::predecessor_map(boost::make_iterator_property_map(previous.begin(), index))
                .distance_map(boost::make_iterator_property_map(distance.begin(), index)));
        for (std::size_t v = 1; v < virtuals.size(); ++v) {
            const std::size_t goal = nodes + v;
            if (previous[goal] == goal || !(distance[goal] < std::numeric_limits<double>::max()))
                continue; // not reached: the next nearest end
            Route route;
            route.lengthM = distance[goal];
            for (std::size_t x = goal;; x = previous[x]) {
                route.pointsM.push_back(x >= nodes ? virtuals[x - nodes]->point
                                                   : at(n, std::uint32_t(x)));
                if (x == nodes || previous[x] == x) break;
            }
            std::reverse(route.pointsM.begin(), route.pointsM.end());
            return route;
        }
    }
    return fail(ErrorCode::InvalidArgument,
                "no path on the road network between the route's ends (tried the " +
                    std::to_string(ends[0].size()) + " and " + std::to_string(ends[1].size()) +
                    " nearest roads)");
}

} // namespace loamap
