// SPDX-License-Identifier: MIT
// The C API's frame loop and gestures: a CameraController per renderer, the app's
// clock advanced by loamap_update, render on demand through MapRenderer::needsFrame.
#include "capi/CApi.h"

#include <cmath>

using namespace loamap_capi;

namespace {

bool finite(std::initializer_list<double> values) {
    for (double v : values)
        if (!std::isfinite(v)) return false;
    return true;
}

// Runs a gesture on the controller and shows its camera at once (picks see it).
template <typename F> loamap_status gesture(loamap_renderer *r, F &&f) {
    if (!r) return invalid("renderer is NULL");
    if (r->width <= 0 || r->height <= 0) return invalid("call loamap_resize before gestures");
    return guarded([&] {
        f(r->controller);
        r->map->setCamera(r->controller.camera());
        return LOAMAP_OK;
    });
}

} // namespace

extern "C" {

loamap_status loamap_resize(loamap_renderer *r, int width, int height, double pixel_ratio) {
    if (!r) return invalid("renderer is NULL");
    if (width <= 0 || height <= 0) return invalid("viewport size must be positive");
    if (!(pixel_ratio > 0.0 && pixel_ratio <= 8.0)) return invalid("pixel ratio must be in (0, 8]");
    r->width = width;
    r->height = height;
    r->controller.setViewport(width, height);
    return withOptions(
        r, [&](loamap::MapOptions &o) { o.labels.devicePixelRatio = float(pixel_ratio); });
}

int loamap_update(loamap_renderer *r, double dt_s) {
    if (!r || !std::isfinite(dt_s) || dt_s < 0.0) return 0;
    if (r->map->isContextLost()) return 0; // nothing can be drawn until it is restored
    try {
        r->clockS += dt_s;
        r->map->update(r->map->camera(), r->clockS); // the clock the location is shown at
        if (r->controller.followOptions().mode != loamap::FollowMode::Off) {
            const loamap::ShownLocation s = r->map->location();
            const loamap::RouteProgress p = r->map->routeProgress();
            // Course up: the route's way on where the position is matched to it, else the
            // position's own heading.
            const double heading = p.valid && !p.offRoute ? p.bearingDeg : s.headingDeg;
            if (s.valid)
                r->controller.setFollowTarget(
                    glm::dvec3(s.positionM, r->map->groundHeight(s.positionM)), heading,
                    s.speedMps);
        }
        const bool moving = r->controller.moving();
        r->controller.update(dt_s);
        if (moving) r->map->setCamera(r->controller.camera());
        r->map->update(r->map->camera(), r->clockS);
        return r->controller.moving() || r->map->needsFrame() ? 1 : 0;
    } catch (...) {
        return 0;
    }
}

int loamap_needs_frame(const loamap_renderer *r) {
    return r && !r->map->isContextLost() && (r->controller.moving() || r->map->needsFrame()) ? 1
                                                                                             : 0;
}

loamap_status loamap_set_follow(loamap_renderer *r, int mode, double distance_m, double pitch_deg,
                                double offset_y) {
    if (!r) return invalid("renderer is NULL");
    if (mode < LOAMAP_FOLLOW_OFF || mode > LOAMAP_FOLLOW_COURSE_UP)
        return invalid("follow: mode is LOAMAP_FOLLOW_OFF, _NORTH_UP or _COURSE_UP");
    loamap::FollowOptions o = r->controller.followOptions();
    o.mode = mode == LOAMAP_FOLLOW_NORTH_UP    ? loamap::FollowMode::NorthUp
             : mode == LOAMAP_FOLLOW_COURSE_UP ? loamap::FollowMode::CourseUp
                                               : loamap::FollowMode::Off;
    if (distance_m > 0.0 && std::isfinite(distance_m)) o.distanceM = distance_m;
    if (pitch_deg > 0.0 && pitch_deg <= 90.0) o.pitchDeg = pitch_deg;
    if (offset_y > 0.0 && offset_y < 1.0) o.screenPoint.y = offset_y;
    r->controller.setFollow(o);
    return LOAMAP_OK;
}

loamap_status loamap_recenter(loamap_renderer *r) {
    if (!r) return invalid("renderer is NULL");
    r->controller.recenter();
    return LOAMAP_OK;
}

loamap_status loamap_render_frame(loamap_renderer *r, int *complete) {
    if (!r) return invalid("renderer is NULL");
    if (r->width <= 0 || r->height <= 0) return invalid("call loamap_resize before rendering");
    return loamap_render(r, r->width, r->height, complete);
}

loamap_status loamap_pan_begin(loamap_renderer *r, double x, double y) {
    if (!finite({x, y})) return invalid("pan: coordinates must be finite");
    return gesture(r, [&](loamap::CameraController &c) { c.panBegin({x, y}); });
}

loamap_status loamap_pan_move(loamap_renderer *r, double x, double y) {
    if (!finite({x, y})) return invalid("pan: coordinates must be finite");
    return gesture(r, [&](loamap::CameraController &c) { c.panMove({x, y}); });
}

loamap_status loamap_pan_end(loamap_renderer *r) {
    return gesture(r, [](loamap::CameraController &c) { c.panEnd(); });
}

loamap_status loamap_zoom_at(loamap_renderer *r, double x, double y, double factor) {
    if (!finite({x, y}) || !(factor > 0.0) || !std::isfinite(factor))
        return invalid("zoom: coordinates must be finite and the factor > 0");
    return gesture(r, [&](loamap::CameraController &c) { c.zoomAt({x, y}, factor); });
}

loamap_status loamap_ground_at(loamap_renderer *r, double x, double y, double *x_m, double *y_m,
                               double *z_m) {
    if (!r || !x_m || !y_m) return invalid("NULL argument");
    if (!finite({x, y})) return invalid("ground: coordinates must be finite");
    if (r->width <= 0 || r->height <= 0) return invalid("ground: call loamap_resize first");
    return guarded([&] {
        const auto p =
            r->map->viewProbe().surfaceAt(r->map->camera(), {x, y}, {r->width, r->height});
        if (!p) return invalid("ground: no ground under that pixel (the sky)");
        *x_m = p->x, *y_m = p->y;
        if (z_m) *z_m = p->z;
        return LOAMAP_OK;
    });
}

loamap_status loamap_rotate(loamap_renderer *r, double delta_heading_deg) {
    if (!finite({delta_heading_deg})) return invalid("rotate: angle must be finite");
    return gesture(r, [&](loamap::CameraController &c) { c.rotate(delta_heading_deg); });
}

loamap_status loamap_tilt(loamap_renderer *r, double delta_pitch_deg) {
    if (!finite({delta_pitch_deg})) return invalid("tilt: angle must be finite");
    return gesture(r, [&](loamap::CameraController &c) { c.tilt(delta_pitch_deg); });
}

loamap_status loamap_fly_to(loamap_renderer *r, double x, double y, double distance, double pitch,
                            double heading, double seconds) {
    if (!finite({x, y, heading}) || !(distance > 0.0) || !(pitch >= 0.0 && pitch <= 90.0) ||
        !(seconds >= 0.0 && seconds < 3600.0))
        return invalid("fly_to: distance > 0, pitch 0..90, seconds 0..3600, all finite");
    return gesture(r, [&](loamap::CameraController &c) {
        c.flyTo({glm::dvec3(x, y, c.view().lookAtM.z), distance, pitch, heading}, seconds);
    });
}

loamap_status loamap_stop_animation(loamap_renderer *r) {
    if (!r) return invalid("renderer is NULL");
    r->controller.stop();
    return LOAMAP_OK;
}

loamap_status loamap_get_view(const loamap_renderer *r, double *x, double *y, double *distance,
                              double *pitch, double *heading) {
    if (!r) return invalid("renderer is NULL");
    const loamap::OrbitView &v = r->controller.view();
    if (x) *x = v.lookAtM.x;
    if (y) *y = v.lookAtM.y;
    if (distance) *distance = v.distanceM;
    if (pitch) *pitch = v.pitchDeg;
    if (heading) *heading = v.headingDeg;
    return LOAMAP_OK;
}

loamap_status loamap_set_camera_limits(loamap_renderer *r, double min_distance_m,
                                       double max_distance_m, double min_pitch_deg,
                                       double max_pitch_deg) {
    if (!r) return invalid("renderer is NULL");
    if (!(min_distance_m > 0.0) || !(max_distance_m >= min_distance_m) ||
        !std::isfinite(max_distance_m) || !(min_pitch_deg >= 0.0) ||
        !(max_pitch_deg >= min_pitch_deg && max_pitch_deg <= 90.0))
        return invalid(
            "limits: 0 < min distance <= max distance, 0 <= min pitch <= max pitch <= 90");
    return guarded([&] {
        loamap::CameraLimits l = r->controller.limits();
        l.minDistanceM = min_distance_m;
        l.maxDistanceM = max_distance_m;
        l.minPitchDeg = min_pitch_deg;
        l.maxPitchDeg = max_pitch_deg;
        r->controller.setLimits(l);
        r->map->setCamera(r->controller.camera());
        return LOAMAP_OK;
    });
}

loamap_status loamap_add_pack(loamap_renderer *r, const loamap_pack *pack, uint32_t *id) {
    if (!r || !pack) return invalid("NULL argument");
    return guarded([&] {
        auto added = r->map->addPack(pack->reader);
        if (!added) return failWith(added.error());
        if (id) *id = *added;
        return LOAMAP_OK;
    });
}

loamap_status loamap_remove_pack(loamap_renderer *r, uint32_t id) {
    if (!r) return invalid("renderer is NULL");
    return guarded([&] {
        return r->map->removePack(id) ? LOAMAP_OK : invalid("no pack was added with this id");
    });
}

loamap_status loamap_context_lost(loamap_renderer *r) {
    if (!r) return invalid("renderer is NULL");
    return guarded([&] {
        r->map->contextLost();
        return LOAMAP_OK;
    });
}

loamap_status loamap_context_restored(loamap_renderer *r) {
    if (!r) return invalid("renderer is NULL");
    return guarded([&] {
        auto ok = r->map->contextRestored();
        return ok ? LOAMAP_OK : failWith(ok.error());
    });
}

loamap_status loamap_trim_memory(loamap_renderer *r, int level) {
    if (!r) return invalid("renderer is NULL");
    if (level < LOAMAP_TRIM_LIGHT || level > LOAMAP_TRIM_COMPLETE)
        return invalid("trim: level is LOAMAP_TRIM_LIGHT, _MODERATE or _COMPLETE");
    return guarded([&] {
        r->map->trimMemory(level == LOAMAP_TRIM_LIGHT      ? 0.5
                           : level == LOAMAP_TRIM_MODERATE ? 0.25
                                                           : 0.0);
        return LOAMAP_OK;
    });
}

} // extern "C"
