// SPDX-License-Identifier: MIT
#include <loamap/Planar.h>
#include <loamap/Route.h>

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/strong_components.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <string>

namespace loamap {

namespace {

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                                    boost::property<boost::edge_weight_t, double>>;

// Each end tries the nearest roads in turn (those within kSlackM of the nearest), then the
// nearest roads of the network's main part (mainPart), then the other roads within
// kFallbackM: the very nearest road may be a piece cut off by the extent, or a one-way stub
// that leads nowhere, while a street a little further on belongs to the connected network.
constexpr std::size_t kCandidates = 8;
constexpr double kSlackM = 25.0;
constexpr double kFallbackM = 300.0;

bool usable(const pack::NetworkRoad &r, TravelMode mode) {
    return mode == TravelMode::Walk || r.roadClass >= 1;
}

glm::dvec2 at(const pack::RoadNetwork &n, std::uint32_t k) {
    return {double(n.nodesM[k][0]), double(n.nodesM[k][1])};
}

// Which directions of `road` `mode` may travel: along its nodes, against them.
std::pair<bool, bool> directions(const pack::NetworkRoad &road, TravelMode mode) {
    const bool car = mode == TravelMode::Car;
    return {!car || !(road.flags & pack::kRoadFlagOnewayBackward),
            !car || !(road.flags & pack::kRoadFlagOnewayForward)};
}

// The nodes of the network's largest strongly connected part for `mode` (OSRM's and Valhalla's
// "big component"): between any two of them there is a path both ways.
std::vector<bool> mainPart(const pack::RoadNetwork &n, TravelMode mode) {
    Graph g(n.nodesM.size());
    for (const pack::NetworkRoad &road : n.roads) {
        if (!usable(road, mode)) continue;
        const auto [forward, backward] = directions(road, mode);
        for (std::size_t i = 0; i + 1 < road.nodes.size(); ++i) {
            if (forward) boost::add_edge(road.nodes[i], road.nodes[i + 1], 0.0, g);
            if (backward) boost::add_edge(road.nodes[i + 1], road.nodes[i], 0.0, g);
        }
    }
    std::vector<std::size_t> part(n.nodesM.size());
    const std::size_t parts = boost::strong_components(
        g, boost::make_iterator_property_map(part.begin(), boost::get(boost::vertex_index, g)));
    std::vector<std::size_t> size(parts, 0);
    for (const std::size_t p : part)
        ++size[p];
    const std::size_t main = std::size_t(std::max_element(size.begin(), size.end()) - size.begin());
    std::vector<bool> in(n.nodesM.size());
    for (std::size_t k = 0; k < part.size(); ++k)
        in[k] = part[k] == main;
    return in;
}

// A point on a usable road's segment: segment i joins nodes[i] and nodes[i + 1].
struct Snap {
    std::size_t road = 0, segment = 0;
    double t = 0.0; // 0 at nodes[i] .. 1 at nodes[i + 1]
    glm::dvec2 point{0.0};
    double distanceM = std::numeric_limits<double>::infinity();
};

// The nearest point of each usable road to `p` within `maxM`, nearest first, on segments whose
// two nodes are in `main` (where given); `nearestM` gets the nearest distance of all.
std::vector<Snap> nearestPerRoad(const pack::RoadNetwork &n, glm::dvec2 p, TravelMode mode,
                                 double maxM, const std::vector<bool> *main, double *nearestM) {
    std::vector<Snap> best;
    *nearestM = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < n.roads.size(); ++r) {
        const pack::NetworkRoad &road = n.roads[r];
        if (!usable(road, mode)) continue;
        Snap s;
        for (std::size_t i = 0; i + 1 < road.nodes.size(); ++i) {
            if (main && !((*main)[road.nodes[i]] && (*main)[road.nodes[i + 1]])) continue;
            const glm::dvec2 a = at(n, road.nodes[i]), b = at(n, road.nodes[i + 1]);
            const planar::SegmentPoint q = planar::nearestOnSegment(p, a, b);
            if (q.distance < s.distanceM) s = {r, i, q.t, q.point, q.distance};
        }
        *nearestM = std::min(*nearestM, s.distanceM);
        if (s.distanceM <= maxM) best.push_back(s);
    }
    std::sort(best.begin(), best.end(),
              [](const Snap &a, const Snap &b) { return a.distanceM < b.distanceM; });
    return best;
}

// The ends an end tries, in order: the nearest roads, the main part's nearest, the others
// near it (each road once).
std::vector<Snap> candidates(const pack::RoadNetwork &n, glm::dvec2 p, TravelMode mode, double maxM,
                             const std::vector<bool> &main, double *nearestM) {
    std::vector<Snap> all = nearestPerRoad(n, p, mode, maxM, nullptr, nearestM);
    double nearestMain = 0.0;
    std::vector<Snap> inMain = nearestPerRoad(n, p, mode, maxM, &main, &nearestMain);
    std::vector<Snap> out;
    auto take = [&](const std::vector<Snap> &from, double withinM) {
        std::size_t taken = 0;
        for (const Snap &s : from) {
            if (taken == kCandidates || s.distanceM > withinM) break;
            if (std::any_of(out.begin(), out.end(),
                            [&](const Snap &o) { return o.road == s.road; }))
                continue;
            out.push_back(s), ++taken;
        }
    };
    take(all, *nearestM + kSlackM);
    take(inMain, std::min(nearestMain + kSlackM, *nearestM + kFallbackM));
    take(all, *nearestM + kFallbackM);
    return out;
}

std::string metres(double m) { return std::to_string(long(std::lround(m))) + " m"; }

} // namespace

Result<Route> shortestRoute(const pack::RoadNetwork &n, glm::dvec2 fromM, glm::dvec2 toM,
                            const RouteOptions &o) {
    if (n.empty()) return fail(ErrorCode::InvalidArgument, "the pack has no road network");
    double nearest[2];
    const std::vector<bool> main = mainPart(n, o.mode);
    const std::vector<Snap> ends[2] = {candidates(n, fromM, o.mode, o.maxSnapM, main, &nearest[0]),
                                       candidates(n, toM, o.mode, o.maxSnapM, main, &nearest[1])};
    for (int e = 0; e < 2; ++e)
        if (ends[e].empty())
            return fail(ErrorCode::InvalidArgument,
                        std::string(e == 0 ? "route start" : "route end") + " is " +
                            (std::isfinite(nearest[e]) ? metres(nearest[e])
                                                       : std::string("arbitrarily far")) +
                            " from the nearest usable road (limit " + metres(o.maxSnapM) + ")");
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
            const auto [forward, backward] = directions(road, o.mode);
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
                const glm::dvec2 p =
                    x >= nodes ? virtuals[x - nodes]->point : at(n, std::uint32_t(x));
                if (route.pointsM.empty() || route.pointsM.back() != p) // an end on a node: once
                    route.pointsM.push_back(p);
                if (x == nodes || previous[x] == x) break;
            }
            std::reverse(route.pointsM.begin(), route.pointsM.end());
            route.snapM = {glm::distance(fromM, start.point),
                           glm::distance(toM, virtuals[v]->point)};
            route.maneuvers = routeManeuvers(n, route.pointsM);
            return route;
        }
    }
    return fail(ErrorCode::InvalidArgument,
                "no path on the road network between the route's ends (tried the " +
                    std::to_string(ends[0].size()) + " and " + std::to_string(ends[1].size()) +
                    " nearest roads)");
}

} // namespace loamap
