// SPDX-License-Identifier: MIT
// Routes on the pack's road network (issue 13): the shortest path between two points, each
// snapped to the nearest road, by length (Dijkstra, Boost.Graph), one-way streets respected
// for cars and ignored on foot.
#pragma once

#include <loamap/Result.h>
#include <loamap/pack/Manifest.h>

#include <glm/glm.hpp>

#include <vector>

namespace loamap {

enum class TravelMode { Car, Walk };

struct RouteOptions {
    TravelMode mode = TravelMode::Car; ///< car: class >= 1 roads, one-way respected
    double maxSnapM = 500.0;           ///< an end farther than this from every road is an error
};

struct Route {
    std::vector<glm::dvec2> pointsM; ///< local metres, from the snapped start to the snapped end
    double lengthM = 0.0;
};

/** The shortest route from `fromM` to `toM` (local metres). Errors (InvalidArgument) name the
 *  problem: an empty network, an end too far from any usable road, no path between them. */
Result<Route> shortestRoute(const pack::RoadNetwork &network, glm::dvec2 fromM, glm::dvec2 toM,
                            const RouteOptions &options = {});

} // namespace loamap
