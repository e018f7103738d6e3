// SPDX-License-Identifier: MIT
#include "RouteArgs.h"

#include <loamap/Choremes.h>
#include <loamap/FileIo.h>
#include <loamap/Geodesy.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

namespace loamap::tools {

std::set<std::string> withRouteOptions(std::set<std::string> v) {
    v.insert({"route", "route-from", "route-to", "route-json", "detail-lens", "camera-lens",
              "lens-soft", "location", "follow", "marker", "marker-text"});
    return v;
}

std::set<std::string> withRouteFlags(std::set<std::string> f) {
    f.insert("walk");
    return f;
}

namespace {

Result<void> writeRouteJson(const std::string &path, const Route &route, bool choremes) {
    nlohmann::ordered_json j;
    j["length_m"] = route.lengthM;
    auto &points = j["points_m"] = nlohmann::ordered_json::array();
    for (const glm::dvec2 &p : route.pointsM)
        points.push_back({std::round(p.x * 100.0) / 100.0, std::round(p.y * 100.0) / 100.0});
    j["snap_m"] = {route.snapM[0], route.snapM[1]};
    auto &maneuvers = j["maneuvers"] = nlohmann::ordered_json::array();
    for (const Maneuver &m : route.maneuvers) {
        nlohmann::ordered_json e;
        e["type"] = maneuverTypeName(m.type);
        e["modifier"] = maneuverModifierName(m.modifier);
        e["street"] = m.street;
        e["distance_m"] = std::round(m.distanceM * 10.0) / 10.0;
        e["point_m"] = {std::round(m.pointM.x * 100.0) / 100.0,
                        std::round(m.pointM.y * 100.0) / 100.0};
        e["turn_deg"] = std::round(m.turnDeg);
        if (m.type == ManeuverType::Roundabout) e["exit"] = m.exit;
        maneuvers.push_back(std::move(e));
    }
    if (choremes) { // the schematic the map draws far out (Choremes.h)
        const ChoremeRoute c = choremeRoute(route.pointsM, route.maneuvers);
        auto rounded = [](const std::vector<glm::dvec2> &pts) {
            auto out = nlohmann::ordered_json::array();
            for (const glm::dvec2 &p : pts)
                out.push_back({std::round(p.x * 100.0) / 100.0, std::round(p.y * 100.0) / 100.0});
            return out;
        };
        j["choreme_points_m"] = rounded(c.pointsM);
        j["choreme_corners_m"] = rounded(c.cornersM);
        j["choreme_corner_points"] = c.routePoints;
        j["choreme_leg_deg"] = c.legDirectionDeg;
        j["choreme_leg_m"] = c.legLengthM;
        j["choreme_street_m"] = c.streetLengthM;
        j["choreme_worst_length_error"] = c.worstLengthError;
    }
    const std::string json =
        j.dump(1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
    return writeFileAtomically(
        path, std::span(reinterpret_cast<const std::uint8_t *>(json.data()), json.size()));
}

} // namespace

Result<std::optional<Route>> routeFromArgs(const Args &args, const pack::PackReader &pack) {
    return routeFromArgs(args, pack.manifest().origin, pack.manifest().roads);
}

Result<std::optional<Route>> routeFromArgs(const Args &args, const MapRenderer &map) {
    return routeFromArgs(args, map.manifest().origin, map.roadNetwork());
}

Result<std::optional<Route>> routeFromArgs(const Args &args, const pack::Origin &o,
                                           const pack::RoadNetwork &network) {
    const bool between = args.has("route-from") || args.has("route-to");
    if (args.has("route") && between)
        return fail(ErrorCode::InvalidArgument,
                    "--route and --route-from/--route-to exclude each other");
    Route route;
    if (auto file = args.get("route")) {
        auto text = readTextFile(*file, "the route file");
        if (!text) return tl::unexpected(text.error());
        auto pts = routeFromGeoJson(*text, o, *file);
        if (!pts) return tl::unexpected(pts.error());
        route.pointsM = std::move(*pts);
        route.lengthM = polylineLength(route.pointsM);
        route.maneuvers = routeManeuvers(network, route.pointsM);
    } else if (between) {
        if (!args.has("route-from") || !args.has("route-to"))
            return fail(ErrorCode::InvalidArgument, "--route-from and --route-to go together");
        glm::dvec2 ends[2];
        for (int e = 0; e < 2; ++e) {
            auto ll = args.numbers(e == 0 ? "route-from" : "route-to", 2);
            if (!ll) return tl::unexpected(ll.error());
            if (std::abs((*ll)[0]) > 90.0 || std::abs((*ll)[1]) > 180.0)
                return fail(ErrorCode::InvalidArgument, "route ends are LAT,LON in degrees");
            ends[e] = glm::dvec2(
                geodeticToEnu(o.latDeg, o.lonDeg, o.heightM, (*ll)[0], (*ll)[1], o.heightM));
        }
        RouteOptions ro;
        ro.mode = args.has("walk") ? TravelMode::Walk : TravelMode::Car;
        auto r = shortestRoute(network, ends[0], ends[1], ro);
        if (!r) return tl::unexpected(r.error());
        route = std::move(*r);
        std::fprintf(stderr, "route: %.0f m, %zu points (%s)\n", route.lengthM,
                     route.pointsM.size(), args.has("walk") ? "walking" : "driving");
    } else {
        if (args.has("route-json"))
            return fail(ErrorCode::InvalidArgument, "--route-json needs a route");
        return std::optional<Route>{};
    }
    if (auto path = args.get("route-json"))
        if (auto w = writeRouteJson(*path, route, args.get("choremes").value_or("off") == "on"); !w)
            return tl::unexpected(w.error());
    return std::optional<Route>(std::move(route));
}

Result<void> applyRouteAndLenses(const Args &args, const std::optional<Route> &route,
                                 MapRenderer &map) {
    if (route)
        if (auto ok = map.setRoute(route->pointsM); !ok) return ok;
    if (args.has("location")) {
        const auto text = *args.get("location");
        const auto commas = std::count(text.begin(), text.end(), ',');
        if (commas < 1 || commas > 3)
            return fail(ErrorCode::InvalidArgument, "--location is LAT,LON[,HEADING[,ACCURACY]]");
        auto v = args.numbers("location", std::size_t(commas + 1));
        if (!v) return tl::unexpected(v.error());
        Location fix;
        fix.latDeg = (*v)[0], fix.lonDeg = (*v)[1];
        if (v->size() > 2) fix.headingDeg = (*v)[2];
        if (v->size() > 3) fix.accuracyM = (*v)[3];
        fix.timeS = std::numeric_limits<double>::quiet_NaN(); // now
        if (auto ok = map.setLocation(fix); !ok)
            return fail(ErrorCode::InvalidArgument, "--location: " + ok.error().message);
    }
    if (args.has("marker")) {
        auto v = args.numbers("marker", 2);
        if (!v) return tl::unexpected(v.error());
        const pack::Origin &o = map.manifest().origin;
        Marker m;
        m.id = 1;
        m.positionM =
            glm::dvec2(geodeticToEnu(o.latDeg, o.lonDeg, o.heightM, (*v)[0], (*v)[1], o.heightM));
        m.width = 24, m.height = 32, m.priority = 100;
        m.text = args.get("marker-text").value_or("");
        // A red pin: a disc with a white dot above a point at the bottom centre (premultiplied).
        for (int y = 0; y < m.height; ++y)
            for (int x = 0; x < m.width; ++x) {
                const double dx = x + 0.5 - 12.0, dy = y + 0.5 - 11.0, r = std::hypot(dx, dy);
                const bool tip = y >= 16 && std::abs(dx) <= 0.6 * (32.0 - y);
                const double a = std::clamp(11.0 - r, 0.0, 1.0);
                const double cover = tip ? 1.0 : a, white = std::clamp(4.5 - r, 0.0, 1.0);
                const double red = cover * (1.0 - white);
                m.rgba.insert(m.rgba.end(), {std::uint8_t(std::lround(255 * (0.85 * red + white))),
                                             std::uint8_t(std::lround(255 * (0.15 * red + white))),
                                             std::uint8_t(std::lround(255 * (0.15 * red + white))),
                                             std::uint8_t(std::lround(255 * cover))});
            }
        if (auto ok = map.setMarker(m); !ok)
            return fail(ErrorCode::InvalidArgument, "--marker: " + ok.error().message);
    }
    auto soft = args.number("lens-soft", 0.0);
    if (!soft) return tl::unexpected(soft.error());
    if (args.has("detail-lens")) {
        const auto text = *args.get("detail-lens");
        const bool withLoa = std::count(text.begin(), text.end(), ',') == 3;
        auto v = args.numbers("detail-lens", withLoa ? 4 : 3);
        if (!v) return tl::unexpected(v.error());
        GeneralizationLens l;
        l.centreM = {(*v)[0], (*v)[1]};
        l.radiusM = (*v)[2];
        if (withLoa) {
            if (!((*v)[3] >= 0.0 && (*v)[3] < 256.0 && (*v)[3] == std::floor((*v)[3])))
                return fail(ErrorCode::InvalidArgument, "--detail-lens: the LOA is a whole number");
            l.loa = std::uint32_t((*v)[3]);
        }
        l.softM = *soft;
        l.priority = 10;
        if (auto id = map.addLens(l); !id)
            return fail(ErrorCode::InvalidArgument, "--detail-lens: " + id.error().message);
    }
    if (args.has("camera-lens")) {
        auto r = args.number("camera-lens", 0.0);
        if (!r) return tl::unexpected(r.error());
        GeneralizationLens l;
        l.anchor = LensAnchor::LookAt;
        l.radiusM = *r;
        l.softM = *soft;
        if (auto id = map.addLens(l); !id)
            return fail(ErrorCode::InvalidArgument, "--camera-lens: " + id.error().message);
    }
    return {};
}

Result<Camera> followCamera(const Args &args, MapRenderer &map, const Camera &camera, int width,
                            int height) {
    const auto mode = args.get("follow");
    if (!mode || *mode == "off") return camera;
    FollowOptions o;
    if (*mode == "north-up")
        o.mode = FollowMode::NorthUp;
    else if (*mode == "course-up")
        o.mode = FollowMode::CourseUp;
    else
        return fail(ErrorCode::InvalidArgument, "--follow is off, north-up or course-up");
    const ShownLocation s = map.location();
    if (!s.valid) return fail(ErrorCode::InvalidArgument, "--follow needs --location");
    CameraController c(OrbitView::of(camera));
    c.setProbe(&map.viewProbe());
    c.setViewport(width, height);
    o.distanceM = OrbitView::of(camera).distanceM;
    o.pitchDeg = OrbitView::of(camera).pitchDeg;
    c.setFollow(o);
    const RouteProgress p = map.routeProgress();
    const double heading = p.valid && !p.offRoute ? p.bearingDeg : s.headingDeg;
    for (int frame = 0; frame < 90; ++frame) {
        c.setFollowTarget(glm::dvec3(s.positionM, map.groundHeight(s.positionM)), heading, 0.0);
        c.update(1.0 / 30.0);
    }
    return c.camera();
}

} // namespace loamap::tools
