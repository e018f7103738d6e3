// SPDX-License-Identifier: MIT
// Routes on the pack's road network: the shortest path between two points by length
// (Dijkstra, Boost.Graph), each end snapped to the nearest road of the network's largest
// strongly connected part, one-way streets respected for cars and ignored on foot; routes from
// GeoJSON (an external router's geometry); the maneuvers along a route.
#pragma once

#include <loamap/Result.h>
#include <loamap/pack/Manifest.h>

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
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

/** What the driver or walker does at a point of the route (OSRM's maneuver types). */
enum class ManeuverType : std::uint8_t { Depart, Turn, Roundabout, Arrive };

/** Which way a turn goes, by the angle between the road directions over kManeuverSpanM before
 *  and after it: straight (a fork within 30 deg), slight (30..55 deg), plain (55..135), sharp
 *  (135..170), u-turn (beyond). */
enum class ManeuverModifier : std::uint8_t {
    None,
    Straight,
    SlightLeft,
    Left,
    SharpLeft,
    SlightRight,
    Right,
    SharpRight,
    UTurn
};

/** The directions are measured this far along the route on each side of a junction, so that a
 *  way's small bends near the junction do not count. */
inline constexpr double kManeuverSpanM = 20.0;

struct Maneuver {
    ManeuverType type = ManeuverType::Turn;
    ManeuverModifier modifier = ManeuverModifier::None;
    std::string street;     ///< the road taken from here (its name, else its ref); may be empty
    double distanceM = 0.0; ///< along the route from the previous maneuver (depart: 0)
    glm::dvec2 pointM{0.0}; ///< where it is (local metres)
    std::size_t point = 0;  ///< its index in the route's points
    double turnDeg = 0.0;   ///< the change of direction, left positive (-180..180]
    std::uint32_t exit = 0; ///< Roundabout: the exit taken, counting from the entry (1 = first)
};

struct Route {
    std::vector<glm::dvec2> pointsM; ///< local metres, from the snapped start to the snapped end
    double lengthM = 0.0;
    /** How far each end was moved to reach the road network (shortestRoute; 0 otherwise). */
    std::array<double, 2> snapM{0.0, 0.0};
    std::vector<Maneuver> maneuvers; ///< depart, the turns and roundabouts, arrive
};

/** The shortest route from `fromM` to `toM` (local metres). Errors (InvalidArgument) name the
 *  problem: an empty network, an end too far from any usable road, no path between them. */
Result<Route> shortestRoute(const pack::RoadNetwork &network, glm::dvec2 fromM, glm::dvec2 toM,
                            const RouteOptions &options = {});

/**
 * The maneuvers along `pointsM` on `network`: depart at the first point, arrive at the last, and
 * between them each junction of the network (a node of three or more road ends, within 2 m of a
 * route point) where the route turns by more than 30 deg, or takes one of two branches that
 * both go on within 30 deg (a fork: straight, slight left or slight right by the other
 * branch). The turn is the angle between the route's directions over kManeuverSpanM before and
 * after the junction; junctions closer than that to the previous maneuver merge into it.
 * Entering a roundabout (kRoadFlagRoundabout) is one Roundabout maneuver with the exit the
 * route leaves by; its inner junctions are none. Works for any route on the network: the
 * router's, or one from GeoJSON that follows its roads.
 */
std::vector<Maneuver> routeManeuvers(const pack::RoadNetwork &network,
                                     std::span<const glm::dvec2> pointsM);

/** The lower-case names of maneuver types and modifiers (OSRM's words: "slight left"). */
const char *maneuverTypeName(ManeuverType type);
const char *maneuverModifierName(ManeuverModifier modifier);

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
