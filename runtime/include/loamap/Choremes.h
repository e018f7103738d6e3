// SPDX-License-Identifier: MIT
// Wayfinding choremes (thesis 3.9.4): a route drawn as a schematic. Its decision points (the
// depart, every maneuver, the arrive) are kept in order; each leg between two of them becomes
// one straight part at a multiple of 45 degrees, as long as the leg is along its streets as far
// as the end points allow; the corners are rounded.
#pragma once

#include <loamap/Route.h>

#include <glm/glm.hpp>

#include <cstddef>
#include <span>
#include <vector>

namespace loamap {

/** The eight directions a choreme's straight parts take. */
inline constexpr double kChoremeSectorDeg = 45.0;
/** A corner is rounded over this share of its shorter leg on each side. */
inline constexpr double kChoremeJoinShare = 0.2;

struct ChoremeRoute {
    /** The drawn line (local metres): the straight parts joined by arcs, from the route's first
     *  point to its last. */
    std::vector<glm::dvec2> pointsM;
    /** The corners: the first point, each decision point, the last point. */
    std::vector<glm::dvec2> cornersM;
    /** For each corner, the index in the route's points of the decision point it stands for. */
    std::vector<std::size_t> routePoints;
    /** Per leg (corner k to k + 1): its direction (a multiple of kChoremeSectorDeg, 0 = east,
     *  counter-clockwise), the drawn length and the length along the route's streets. */
    std::vector<double> legDirectionDeg, legLengthM, streetLengthM;
    /** The largest |drawn - street| / street over the legs; 1 where no lengths along the
     *  sectors reach the end (then the street lengths are drawn and the end is missed). */
    double worstLengthError = 0.0;
};

/**
 * The choreme of a route (`pointsM`, with the maneuvers routeManeuvers found on it): the
 * legs' directions are the eight sectors nearest their chords, changed one at a time to the
 * other side of the chord while that brings the lengths closer; the lengths are the street
 * lengths adjusted by least squares (relative to each leg) so that the last corner is the
 * route's end. Empty points for fewer than two route points.
 */
ChoremeRoute choremeRoute(std::span<const glm::dvec2> pointsM, std::span<const Maneuver> maneuvers);

} // namespace loamap
