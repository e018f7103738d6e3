// SPDX-License-Identifier: MIT
// Routes on the pack's road network: the shortest path between two points, each
// snapped to the nearest road, by length (Dijkstra, Boost.Graph), one-way streets respected
// for cars and ignored on foot; routes from GeoJSON (an external router's geometry).
#pragma once

#include <loamap/Result.h>
#include <loamap/pack/Manifest.h>

#include <glm/glm.hpp>

#include <span>
#include <string>
#include <string_view>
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

/** Length of a polyline (m). */
double polylineLength(std::span<const glm::dvec2> pointsM);

/** A route from GeoJSON text: a LineString (bare, in a Feature, or the first LineString of a
 *  FeatureCollection) of [lon, lat] positions, to local metres about `origin`. Errors
 *  (BadFormat / InvalidArgument) name `sourceName` and the problem: not JSON, no
 *  LineString, fewer than 2 positions, a position that is not two finite numbers in range,
 *  or one farther than 1 km outside the pack's extent. */
Result<std::vector<glm::dvec2>> routeFromGeoJson(std::string_view text, const pack::Origin &origin,
                                                 const std::string &sourceName);

/** The check routeFromGeoJson makes, for routes from any source (C API, apps): at least 2
 *  finite points, none more than 1 km outside the pack's extent. Empty when fine. */
std::string routeProblem(std::span<const glm::dvec2> pointsM, const pack::Origin &origin);

} // namespace loamap
