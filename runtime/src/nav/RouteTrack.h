// SPDX-License-Identifier: MIT
// Progress along the route (loamap/Navigation.h): each fix matched to the route near where the
// last one was, the distance travelled and to the next maneuver, off-route after
// kOffRouteFixes fixes beyond the tolerance.
#pragma once

#include <loamap/Navigation.h>
#include <loamap/Route.h>

#include <span>
#include <vector>

namespace loamap {

class RouteTrack {
  public:
    void setRoute(std::span<const glm::dvec2> pointsM, std::vector<Maneuver> maneuvers);
    void clear();
    /** Matches a fix at `positionM` with horizontal accuracy `accuracyM`. */
    void fix(glm::dvec2 positionM, double accuracyM);
    /** Forgets the fixes (a new trip on the same route). */
    void restart();
    RouteProgress progress() const;
    const std::vector<Maneuver> &maneuvers() const noexcept { return mManeuvers; }
    const std::vector<double> &along() const noexcept { return mAlong; }

  private:
    glm::dvec2 pointAt(double along) const; ///< on the route, clamped to its ends
    std::vector<glm::dvec2> mPoints;
    std::vector<double> mAlong; ///< distance of each point from the start
    std::vector<Maneuver> mManeuvers;
    std::vector<double> mManeuverAt; ///< each maneuver's distance along
    RouteProgress mProgress;
};

} // namespace loamap
