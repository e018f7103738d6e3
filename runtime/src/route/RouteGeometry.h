// SPDX-License-Identifier: MIT
// What the route overlay and the task-adaptive landmarks need from a route: the
// line densified and lifted onto the ground, its turns, and routes from GeoJSON. Pure (no GL).
#pragma once

#include <loamap/Result.h>
#include <loamap/Route.h>
#include <loamap/pack/Manifest.h>

#include <glm/glm.hpp>

#include <memory>
#include <span>
#include <string_view>
#include <vector>

namespace loamap {

/** The ground height the network's nodes give at a point: inverse-distance weights of the
 *  nodes within `reachM`, else the nearest node; 0 without node heights. Keeps `network`. */
class NetworkGround {
  public:
    explicit NetworkGround(const pack::RoadNetwork &network, double reachM = 60.0);
    ~NetworkGround();
    NetworkGround(const NetworkGround &) = delete;
    NetworkGround &operator=(const NetworkGround &) = delete;
    double at(glm::dvec2 pointM) const;

  private:
    struct Grid;
    const pack::RoadNetwork &mNetwork;
    double mReachM;
    std::unique_ptr<Grid> mGrid; // null without node heights
};

/** `pointsM` with points added so no segment is longer than `stepM` (> 0), each at the ground
 *  height the network's nodes give (inverse-distance weights of the nearest nodes within
 *  `reachM`, else the nearest node; 0 without node heights). */
std::vector<glm::dvec3> routeOnGround(std::span<const glm::dvec2> pointsM,
                                      const pack::RoadNetwork &network, double stepM,
                                      double reachM = 60.0);

/** Decision points: both ends and every place where the heading turns by at least
 *  `minTurnDeg` within `windowM` of travel (a bend of a curved street spread over more than
 *  the window is no turn). */
std::vector<glm::dvec2> routeTurns(std::span<const glm::dvec2> pointsM, double minTurnDeg = 30.0,
                                   double windowM = 30.0);

} // namespace loamap
