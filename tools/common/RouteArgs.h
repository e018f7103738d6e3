// SPDX-License-Identifier: MIT
// The route and lens options shared by loamap-render and loamap-bench.
#pragma once

#include <loamap/Args.h>
#include <loamap/MapRenderer.h>
#include <loamap/Route.h>
#include <loamap/pack/PackReader.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace loamap::tools {

/** Adds --route FILE --route-from LAT,LON --route-to LAT,LON --route-json FILE
 *  --detail-lens X,Y,R[,LOA] --camera-lens R --lens-soft M --location LAT,LON[,HEADING[,ACC]]
 *  --follow off|north-up|course-up. */
std::set<std::string> withRouteOptions(std::set<std::string> valued);
/** Adds --walk. */
std::set<std::string> withRouteFlags(std::set<std::string> flags);

/** The route the arguments ask for, if any: a GeoJSON LineString (--route) or the shortest
 *  path on the pack's network (--route-from/--route-to, --walk), written to --route-json as
 *  {"length_m", "points_m"} in the pack's ENU metres. Errors name the problem. */
Result<std::optional<Route>> routeFromArgs(const Args &args, const pack::PackReader &pack);
/** The same on the map's network (MapRenderer::roadNetwork: every pack's, joined), in the
 *  first pack's frame: a route from one region to its neighbour. */
Result<std::optional<Route>> routeFromArgs(const Args &args, const MapRenderer &map);
/** The same in the frame of `origin` on `network`. */
Result<std::optional<Route>> routeFromArgs(const Args &args, const pack::Origin &origin,
                                           const pack::RoadNetwork &network);

/** Sets the route, the location and the lenses the arguments ask for on `map`. */
Result<void> applyRouteAndLenses(const Args &args, const std::optional<Route> &route,
                                 MapRenderer &map);

/** With --follow north-up|course-up and a --location: the camera the follow camera settles to
 *  from `camera` (3 s of 30 frames a second, through the map's view probe); else `camera`. */
Result<Camera> followCamera(const Args &args, MapRenderer &map, const Camera &camera, int width,
                            int height);

} // namespace loamap::tools
