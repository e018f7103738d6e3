// SPDX-License-Identifier: MIT
// The C API: a thin shell over MapRenderer. Nothing throws across it.
#include "capi/CApi.h"

#include <loamap/Geodesy.h>
#include <loamap/MapRenderer.h>
#include <loamap/Route.h>
#include <loamap/loamap.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

using namespace loamap_capi;

// Helpers with C++ linkage: they take and return C++ types.
namespace {
loamap::GeneralizationLens lensOf(const loamap_lens &l) {
    loamap::GeneralizationLens g;
    g.shape = l.shape == LOAMAP_LENS_POLYGON    ? loamap::LensShape::Polygon
              : l.shape == LOAMAP_LENS_POLYLINE ? loamap::LensShape::Polyline
                                                : loamap::LensShape::Circle;
    g.anchor = l.follow_look_at == 2   ? loamap::LensAnchor::Location
               : l.follow_look_at != 0 ? loamap::LensAnchor::LookAt
                                       : loamap::LensAnchor::World;
    g.centreM = {l.centre_x, l.centre_y};
    g.radiusM = l.radius_m;
    for (size_t i = 0; l.points_xy && i < l.point_count; ++i)
        g.pointsM.emplace_back(l.points_xy[2 * i], l.points_xy[2 * i + 1]);
    g.offsetM = {l.offset_x, l.offset_y};
    g.loa = l.loa;
    g.priority = l.priority;
    g.softM = l.soft_m;
    return g;
}
bool knownShape(const loamap_lens &l) {
    return (l.shape == LOAMAP_LENS_CIRCLE || l.shape == LOAMAP_LENS_POLYGON ||
            l.shape == LOAMAP_LENS_POLYLINE) &&
           (l.points_xy || l.point_count == 0);
}
} // namespace

extern "C" {

const char *loamap_last_error(void) { return tLastError.c_str(); }

loamap_status loamap_pack_open(const char *path, loamap_pack **out) {
    if (!out) return invalid("out is NULL");
    *out = nullptr;
    if (!path) return invalid("path is NULL");
    return guarded([&] {
        auto r = loamap::pack::PackReader::open(path);
        if (!r) return failWith(r.error());
        *out = new loamap_pack{std::make_shared<const loamap::pack::PackReader>(std::move(*r))};
        return LOAMAP_OK;
    });
}

loamap_status loamap_pack_open_fd(int fd, int64_t offset, int64_t length, const char *name,
                                  loamap_pack **out) {
    if (!out) return invalid("out is NULL");
    *out = nullptr;
    if (fd < 0 || offset < 0 || length < 0) return invalid("fd, offset and length must be >= 0");
    return guarded([&] {
        auto r = loamap::pack::PackReader::openFd(fd, std::uint64_t(offset), std::uint64_t(length),
                                                  name ? name : "pack (fd)");
        if (!r) return failWith(r.error());
        *out = new loamap_pack{std::make_shared<const loamap::pack::PackReader>(std::move(*r))};
        return LOAMAP_OK;
    });
}

loamap_status loamap_pack_info(const loamap_pack *pack, uint32_t *loaCount, double *lat,
                               double *lon) {
    if (!pack) return invalid("pack is NULL");
    const auto &m = pack->reader->manifest();
    if (loaCount) *loaCount = static_cast<uint32_t>(m.loas.size());
    if (lat) *lat = m.origin.latDeg;
    if (lon) *lon = m.origin.lonDeg;
    return LOAMAP_OK;
}

void loamap_pack_destroy(loamap_pack *pack) { delete pack; }

loamap_status loamap_renderer_create(const loamap_pack *pack, loamap_renderer **out) {
    if (!out) return invalid("out is NULL");
    *out = nullptr;
    if (!pack) return invalid("pack is NULL");
    return guarded([&] {
        auto m = loamap::MapRenderer::create(pack->reader);
        if (!m) return failWith(m.error());
        auto r = std::make_unique<loamap_renderer>();
        r->map = std::move(*m);
        r->origin = pack->reader->manifest().origin;
        loamap::CameraLimits limits; // permissive: an app narrows them
        limits.minDistanceM = 1.0;
        limits.maxDistanceM = 1e6;
        limits.minPitchDeg = 0.0;
        r->controller.setLimits(limits);
        applyCamera(r.get(), r->map->camera());
        r->controller.setHome(r->controller.view());
        r->controller.setProbe(&r->map->viewProbe());
        *out = r.release();
        return LOAMAP_OK;
    });
}

void loamap_renderer_destroy(loamap_renderer *r) { delete r; }

loamap_status loamap_set_camera_look_at(loamap_renderer *r, double x, double y, double distance,
                                        double pitch, double heading) {
    if (!r) return invalid("renderer is NULL");
    if (!(distance > 0.0) || !(pitch >= 0.0 && pitch <= 90.0) || !std::isfinite(x) ||
        !std::isfinite(y) || !std::isfinite(heading))
        return invalid("camera: distance must be > 0, pitch 0..90, all values finite");
    return guarded([&] {
        applyCamera(r, loamap::Camera::lookAt(glm::dvec3(x, y, 0.0), distance, pitch, heading));
        return LOAMAP_OK;
    });
}

loamap_status loamap_set_camera_enu(loamap_renderer *r, const double eye[3],
                                    const double target[3]) {
    if (!r || !eye || !target) return invalid("NULL argument");
    loamap::Camera c;
    c.eyeEnu = glm::dvec3(eye[0], eye[1], eye[2]);
    c.targetEnu = glm::dvec3(target[0], target[1], target[2]);
    const glm::dvec3 f = c.targetEnu - c.eyeEnu;
    if (!(glm::length(f) > 1e-6) || !std::isfinite(glm::length(f)))
        return invalid("eye and target coincide or are not finite");
    if (std::abs(glm::normalize(f).z) > 0.9999)
        c.upEnu = glm::dvec3(0.0, 1.0, 0.0); // straight down: north up
    const double d = glm::length(f);
    c.nearM = std::max(0.1, d * 1e-3);
    c.farM = std::max(1000.0, d * 20.0);
    return guarded([&] {
        applyCamera(r, c);
        return LOAMAP_OK;
    });
}

loamap_status loamap_set_camera_geodetic(loamap_renderer *r, double lat, double lon, double alt,
                                         double pitch, double heading) {
    if (!r) return invalid("renderer is NULL");
    if (!(std::abs(lat) <= 90.0) || !(std::abs(lon) <= 360.0) || !std::isfinite(alt) ||
        !(pitch >= 0.0 && pitch <= 90.0) || !std::isfinite(heading))
        return invalid("camera: latitude/longitude/altitude/pitch out of range");
    const auto &o = r->origin;
    const glm::dvec3 eye = loamap::geodeticToEnu(o.latDeg, o.lonDeg, o.heightM, lat, lon, alt);
    return guarded([&] {
        applyCamera(r, loamap::Camera::fromEye(eye, pitch, heading));
        return LOAMAP_OK;
    });
}

loamap_status loamap_set_transition(loamap_renderer *r, int mode) {
    if (mode != LOAMAP_TRANSITION_ALPHA && mode != LOAMAP_TRANSITION_VERTICAL)
        return invalid("unknown transition");
    return withOptions(r, [&](loamap::MapOptions &o) {
        o.loa.transition = mode == LOAMAP_TRANSITION_VERTICAL ? loamap::TransitionMode::Vertical
                                                              : loamap::TransitionMode::Alpha;
    });
}

loamap_status loamap_set_view(loamap_renderer *r, int mode, double angle, double seconds) {
    if (mode != LOAMAP_VIEW_PERSPECTIVE && mode != LOAMAP_VIEW_BIRDSEYE &&
        mode != LOAMAP_VIEW_PEDESTRIAN)
        return invalid("unknown view mode");
    return withOptions(r, [&](loamap::MapOptions &o) {
        o.view.mode = mode == LOAMAP_VIEW_BIRDSEYE     ? loamap::ViewMode::BirdsEye
                      : mode == LOAMAP_VIEW_PEDESTRIAN ? loamap::ViewMode::Pedestrian
                                                       : loamap::ViewMode::Perspective;
        o.view.bendAngleDeg = angle > 0.0 ? std::optional<double>(angle) : std::nullopt;
        o.view.transitionSeconds = seconds;
    });
}

loamap_status loamap_set_landmarks(loamap_renderer *r, int enabled, int maxLandmarks) {
    return withOptions(r, [&](loamap::MapOptions &o) {
        o.landmarks.enabled = enabled != 0;
        if (maxLandmarks > 0) o.landmarks.maxLandmarks = maxLandmarks;
    });
}

loamap_status loamap_set_snap(loamap_renderer *r, int snap) {
    return withOptions(r, [&](loamap::MapOptions &o) { o.loa.snap = snap != 0; });
}

loamap_status loamap_set_memory_budget(loamap_renderer *r, size_t gpu, size_t cpu) {
    return withOptions(r, [&](loamap::MapOptions &o) {
        o.streaming.gpuBudgetBytes = gpu;
        o.streaming.cpuBudgetBytes = cpu;
    });
}

loamap_status loamap_set_route_enu(loamap_renderer *r, const double *xy, size_t count) {
    if (!r || (!xy && count > 0)) return invalid("NULL argument");
    return guarded([&] {
        std::vector<glm::dvec2> pts;
        for (size_t i = 0; i < count; ++i)
            pts.emplace_back(xy[2 * i], xy[2 * i + 1]);
        auto ok = r->map->setRoute(pts);
        return ok ? LOAMAP_OK : failWith(ok.error());
    });
}

loamap_status loamap_set_route(loamap_renderer *r, const double *latLon, size_t count) {
    if (!r || (!latLon && count > 0)) return invalid("NULL argument");
    std::vector<double> xy;
    const auto &o = r->origin;
    for (size_t i = 0; i < count; ++i) {
        const double lat = latLon[2 * i], lon = latLon[2 * i + 1];
        if (!(std::abs(lat) <= 90.0) || !(std::abs(lon) <= 180.0))
            return invalid(
                ("route point " + std::to_string(i) + ": latitude -90..90 and longitude -180..180")
                    .c_str());
        const glm::dvec3 e =
            loamap::geodeticToEnu(o.latDeg, o.lonDeg, o.heightM, lat, lon, o.heightM);
        xy.push_back(e.x), xy.push_back(e.y);
    }
    return loamap_set_route_enu(r, xy.data(), count);
}

loamap_status loamap_route_between(loamap_renderer *r, double fromLat, double fromLon, double toLat,
                                   double toLon, int walk, double *lengthM) {
    if (!r) return invalid("renderer is NULL");
    for (double v : {fromLat, toLat})
        if (!(std::abs(v) <= 90.0)) return invalid("route ends: latitude -90..90");
    for (double v : {fromLon, toLon})
        if (!(std::abs(v) <= 180.0)) return invalid("route ends: longitude -180..180");
    return guarded([&] {
        const auto &o = r->origin;
        const auto enu = [&](double lat, double lon) {
            return glm::dvec2(
                loamap::geodeticToEnu(o.latDeg, o.lonDeg, o.heightM, lat, lon, o.heightM));
        };
        loamap::RouteOptions ro;
        ro.mode = walk ? loamap::TravelMode::Walk : loamap::TravelMode::Car;
        auto route = loamap::shortestRoute(r->map->roadNetwork(), enu(fromLat, fromLon),
                                           enu(toLat, toLon), ro);
        if (!route) return failWith(route.error());
        if (auto ok = r->map->setRoute(route->pointsM); !ok) return failWith(ok.error());
        if (lengthM) *lengthM = route->lengthM;
        return LOAMAP_OK;
    });
}

size_t loamap_maneuver_count(const loamap_renderer *r) {
    return r ? r->map->maneuvers().size() : 0;
}

loamap_status loamap_get_maneuver(const loamap_renderer *r, size_t index, loamap_maneuver *out) {
    if (!r || !out) return invalid("renderer or out is NULL");
    const auto &all = r->map->maneuvers();
    if (index >= all.size()) return invalid("maneuver index out of range");
    const loamap::Maneuver &m = all[index];
    *out = {loamap::maneuverTypeName(m.type),
            loamap::maneuverModifierName(m.modifier),
            m.street.c_str(),
            m.distanceM,
            m.pointM.x,
            m.pointM.y,
            m.turnDeg,
            m.exit};
    return LOAMAP_OK;
}

loamap_status loamap_set_location(loamap_renderer *r, double latDeg, double lonDeg,
                                  double headingDeg, double speedMps, double accuracyM,
                                  double timeS) {
    if (!r) return invalid("renderer is NULL");
    return guarded([&] {
        loamap::Location fix;
        fix.latDeg = latDeg, fix.lonDeg = lonDeg, fix.headingDeg = headingDeg;
        fix.speedMps = speedMps, fix.accuracyM = accuracyM;
        fix.timeS = std::isfinite(timeS) ? timeS : r->clockS;
        if (auto ok = r->map->setLocation(fix); !ok) return failWith(ok.error());
        return LOAMAP_OK;
    });
}

loamap_status loamap_set_location_enu(loamap_renderer *r, double xM, double yM, double headingDeg,
                                      double speedMps, double accuracyM, double timeS) {
    if (!r) return invalid("renderer is NULL");
    return guarded([&] {
        loamap::Location fix;
        fix.headingDeg = headingDeg, fix.speedMps = speedMps, fix.accuracyM = accuracyM;
        fix.timeS = std::isfinite(timeS) ? timeS : r->clockS;
        if (auto ok = r->map->setLocationEnu({xM, yM}, fix); !ok) return failWith(ok.error());
        return LOAMAP_OK;
    });
}

loamap_status loamap_get_route(const loamap_renderer *r, double *xy, size_t capacity,
                               size_t *count) {
    if (!r) return invalid("NULL argument");
    return copyPoints(r->map->route(), xy, capacity, count);
}

loamap_status loamap_clear_location(loamap_renderer *r) {
    if (!r) return invalid("renderer is NULL");
    r->map->clearLocation();
    return LOAMAP_OK;
}

loamap_status loamap_get_location(const loamap_renderer *r, int *valid, double *xM, double *yM,
                                  double *headingDeg, int *stale) {
    if (!r) return invalid("renderer is NULL");
    const loamap::ShownLocation s = r->map->location();
    if (valid) *valid = s.valid ? 1 : 0;
    if (xM) *xM = s.positionM.x;
    if (yM) *yM = s.positionM.y;
    if (headingDeg) *headingDeg = s.headingDeg;
    if (stale) *stale = s.stale ? 1 : 0;
    return LOAMAP_OK;
}

loamap_status loamap_route_progress(const loamap_renderer *r, loamap_progress *out) {
    if (!r || !out) return invalid("renderer or out is NULL");
    const loamap::RouteProgress p = r->map->routeProgress();
    *out = {p.valid ? 1 : 0, p.travelledM, p.remainingM,
            p.nextManeuver,  p.toNextM,    p.offRoute ? 1 : 0};
    return LOAMAP_OK;
}

loamap_status loamap_clear_route(loamap_renderer *r) {
    if (!r) return invalid("renderer is NULL");
    return guarded([&] {
        r->map->clearRoute();
        return LOAMAP_OK;
    });
}

loamap_status loamap_add_lens(loamap_renderer *r, const loamap_lens *lens, uint32_t *id) {
    if (!r || !lens || !id) return invalid("NULL argument");
    if (!knownShape(*lens)) return invalid("lens: unknown shape or NULL points");
    return guarded([&] {
        auto added = r->map->addLens(lensOf(*lens));
        if (!added) return failWith(added.error());
        *id = *added;
        return LOAMAP_OK;
    });
}

loamap_status loamap_update_lens(loamap_renderer *r, uint32_t id, const loamap_lens *lens) {
    if (!r || !lens) return invalid("NULL argument");
    if (!knownShape(*lens)) return invalid("lens: unknown shape or NULL points");
    return guarded([&] {
        auto ok = r->map->updateLens(id, lensOf(*lens));
        return ok ? LOAMAP_OK : failWith(ok.error());
    });
}

loamap_status loamap_remove_lens(loamap_renderer *r, uint32_t id) {
    if (!r) return invalid("renderer is NULL");
    return guarded([&] { return r->map->removeLens(id) ? LOAMAP_OK : invalid("no such lens"); });
}

loamap_status loamap_set_lens_cut(loamap_renderer *r, int perFragment) {
    return withOptions(r, [&](loamap::MapOptions &o) {
        o.loa.lensCut = perFragment ? loamap::LensCut::Fragment : loamap::LensCut::Feature;
    });
}

loamap_status loamap_set_lod_reference(loamap_renderer *r, int ref, const double *focus) {
    if (ref != LOAMAP_LOD_EYE && ref != LOAMAP_LOD_FOCUS) return invalid("unknown LOD reference");
    return withOptions(r, [&](loamap::MapOptions &o) {
        o.loa.reference =
            ref == LOAMAP_LOD_FOCUS ? loamap::LodReference::Focus : loamap::LodReference::Eye;
        o.loa.focusEnu =
            focus ? std::optional(glm::dvec3(focus[0], focus[1], focus[2])) : std::nullopt;
    });
}

loamap_status loamap_set_landmark(loamap_renderer *r, uint32_t index, int enabled, double weight,
                                  double dStart, double dEnd) {
    return withOptions(r, [&](loamap::MapOptions &o) {
        loamap::LandmarkOverride v;
        v.landmark = index;
        v.enabled = enabled != 0;
        if (!std::isnan(weight)) v.weight = float(weight);
        if (!std::isnan(dStart)) v.dStartM = float(dStart);
        if (!std::isnan(dEnd)) v.dEndM = float(dEnd);
        std::erase_if(o.landmarks.overrides,
                      [&](const loamap::LandmarkOverride &x) { return x.landmark == index; });
        o.landmarks.overrides.push_back(v);
    });
}

loamap_status loamap_set_route_boost(loamap_renderer *r, double boostM) {
    return withOptions(r,
                       [&](loamap::MapOptions &o) { o.landmarks.routeTurnBoostM = float(boostM); });
}

loamap_status loamap_set_labels(loamap_renderer *r, int enabled, double sizePx, double ratio) {
    return withOptions(r, [&](loamap::MapOptions &o) {
        o.labels.enabled = enabled != 0;
        if (sizePx > 0.0) o.labels.sizePx = float(sizePx);
        if (ratio > 0.0) o.labels.devicePixelRatio = float(ratio);
    });
}

loamap_status loamap_set_label_style(loamap_renderer *r, const float *fill, const float *halo,
                                     double haloPx) {
    for (const float *c : {fill, halo})
        for (int i = 0; c && i < 4; ++i)
            if (!(c[i] >= 0.0f && c[i] <= 1.0f)) return invalid("label colours are RGBA in 0..1");
    return withOptions(r, [&](loamap::MapOptions &o) {
        if (fill) o.labels.fill = glm::vec4(fill[0], fill[1], fill[2], fill[3]);
        if (halo) o.labels.halo = glm::vec4(halo[0], halo[1], halo[2], halo[3]);
        if (haloPx >= 0.0) o.labels.haloPx = float(haloPx);
    });
}

loamap_status loamap_render(loamap_renderer *r, int width, int height, int *complete) {
    if (!r) return invalid("renderer is NULL");
    if (width <= 0 || height <= 0) return invalid("viewport size must be positive");
    if (r->map->isContextLost())
        return failWith({loamap::ErrorCode::Environment,
                         "the GL context is lost: call loamap_context_restored with a new one "
                         "current",
                         ""});
    return guarded([&] {
        const loamap::FrameStats st = r->map->render(width, height);
        if (complete) *complete = st.complete ? 1 : 0;
        return LOAMAP_OK;
    });
}

loamap_status loamap_pick(loamap_renderer *r, int x, int y, int width, int height, uint32_t *id) {
    if (!r || !id) return invalid("NULL argument");
    if (width <= 0 || height <= 0) return invalid("viewport size must be positive");
    return guarded([&] {
        *id = r->map->pick(x, y, width, height);
        return LOAMAP_OK;
    });
}

} // extern "C"
