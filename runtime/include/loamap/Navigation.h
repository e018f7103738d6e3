// SPDX-License-Identifier: MIT
// The user's position on the map and their progress along the route (MapRenderer::setLocation,
// routeProgress; C: loamap_set_location, loamap_route_progress).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <limits>

namespace loamap {

/** A position fix, as a phone's GPS gives it (about once a second, with noise). */
struct Location {
    double latDeg = 0.0, lonDeg = 0.0;
    /** Course over ground, degrees clockwise from north; NaN: unknown (then taken from the
     *  movement between fixes where it is clear, else shown as a dot). */
    double headingDeg = std::numeric_limits<double>::quiet_NaN();
    double speedMps = 0.0;
    double accuracyM = 10.0; ///< horizontal accuracy (radius), metres
    double timeS = 0.0;      ///< when it was taken, on the clock update() is given (NaN: now)
};

/** Fixes older than this show the position as stale (a grey puck). */
inline constexpr double kLocationStaleS = 5.0;
/** Between fixes the position moves on by speed and heading for at most this long. */
inline constexpr double kLocationPredictS = 2.0;

/** Where the user is shown at a moment: predicted from the last fix, eased towards each new
 *  one (a correction moves at most kLocationEaseMps, so the shown position never jumps). */
struct ShownLocation {
    bool valid = false;
    glm::dvec2 positionM{0.0}; ///< local metres (may lie outside the pack's bounds)
    double headingDeg = std::numeric_limits<double>::quiet_NaN(); ///< NaN: unknown
    double accuracyM = 0.0;
    double speedMps = 0.0;
    bool stale = false; ///< the last fix is older than kLocationStaleS
};
inline constexpr double kLocationEaseMps = 20.0;

/** What MapRenderer::pick (and loamap_pick) returns at the user's position: no feature has
 *  this id (feature ids count from 1 and stay below 2^31). */
inline constexpr std::uint32_t kPickLocation = 0xFFFFFFFEu;

/** The user's progress along the route set, from the fixes matched to it. */
struct RouteProgress {
    bool valid = false;      ///< a route and at least one fix
    double travelledM = 0.0; ///< along the route, to the matched point
    double remainingM = 0.0;
    int nextManeuver = -1; ///< index into the route's maneuvers (-1: none left)
    double toNextM = 0.0;  ///< along the route to it
    /** The last kOffRouteFixes fixes all lay farther from the route than the tolerance
     *  (max(kRouteToleranceM, twice their accuracy)); reported, never re-routed. */
    bool offRoute = false;
    std::uint32_t fixesOff = 0; ///< consecutive fixes beyond the tolerance
    glm::dvec2 matchedM{0.0};   ///< the route point of the last matched fix
    /** The route's direction there, over the next 30 m (degrees clockwise from north). */
    double bearingDeg = 0.0;
};
inline constexpr double kRouteToleranceM = 25.0;
inline constexpr std::uint32_t kOffRouteFixes = 3;

} // namespace loamap
