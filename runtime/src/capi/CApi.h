// SPDX-License-Identifier: MIT
// What the C API's files share: the handles behind the opaque C types and the status helpers.
// Nothing throws across the API: every entry point runs its body through guarded().
#pragma once

#include <loamap/CameraController.h>
#include <loamap/MapRenderer.h>
#include <loamap/loamap.h>

#include <memory>
#include <string>
#include <vector>

struct loamap_pack {
    std::shared_ptr<const loamap::pack::PackReader> reader;
};

struct loamap_renderer {
    std::unique_ptr<loamap::MapRenderer> map;
    loamap::pack::Origin origin;
    // The frame loop (loamap_frame.cpp): gestures, the app clock, the viewport.
    loamap::CameraController controller;
    double clockS = 0.0;
    int width = 0, height = 0;
    // What loamap_feature_info, loamap_poi_info and loamap_attribution hand out (loamap_content).
    std::string infoKind, infoName, infoSource, poiCategory, poiName, poiType;
    mutable std::string attribution; // joined again when the packs shown change
};

namespace loamap_capi {

inline thread_local std::string tLastError;

inline loamap_status statusOf(loamap::ErrorCode code) {
    using C = loamap::ErrorCode;
    switch (code) {
    case C::Io:
        return LOAMAP_ERROR_IO;
    case C::InvalidArgument:
        return LOAMAP_ERROR_INVALID_ARGUMENT;
    case C::BadFormat:
        return LOAMAP_ERROR_BAD_FORMAT;
    case C::Truncated:
        return LOAMAP_ERROR_TRUNCATED;
    case C::Version:
        return LOAMAP_ERROR_VERSION;
    case C::Checksum:
        return LOAMAP_ERROR_CHECKSUM;
    case C::Environment:
        return LOAMAP_ERROR_ENVIRONMENT;
    case C::Shader:
        return LOAMAP_ERROR_SHADER;
    case C::Unsupported:
        return LOAMAP_ERROR_UNSUPPORTED;
    case C::Internal:
        return LOAMAP_ERROR_INTERNAL;
    }
    return LOAMAP_ERROR_INTERNAL;
}

inline loamap_status failWith(const loamap::Error &e) {
    tLastError = e.describe();
    return statusOf(e.code);
}

inline loamap_status invalid(const char *what) {
    tLastError = what;
    return LOAMAP_ERROR_INVALID_ARGUMENT;
}

// Runs `f` and turns any escaping exception (allocation failure, say) into a status.
template <typename F> inline loamap_status guarded(F &&f) {
    try {
        tLastError.clear();
        return f();
    } catch (const std::exception &e) {
        tLastError = std::string("internal error: ") + e.what();
    } catch (...) {
        tLastError = "internal error";
    }
    return LOAMAP_ERROR_INTERNAL;
}

// Applies a change to the renderer's options; MapRenderer::setOptions validates.
template <typename F> inline loamap_status withOptions(loamap_renderer *r, F &&change) {
    if (!r) return invalid("renderer is NULL");
    return guarded([&] {
        loamap::MapOptions o = r->map->options();
        change(o);
        auto s = r->map->setOptions(o);
        return s ? LOAMAP_OK : failWith(s.error());
    });
}

// The C ABI's enums carry the C++ values.
static_assert(int(LOAMAP_TRANSITION_ALPHA) == int(loamap::TransitionMode::Alpha) &&
              int(LOAMAP_TRANSITION_VERTICAL) == int(loamap::TransitionMode::Vertical));

/** Sets the renderer's camera and the controller's view to `camera` (the frame loop's gestures
 *  start from it). */
inline void applyCamera(loamap_renderer *r, const loamap::Camera &camera) {
    r->controller.setView(loamap::OrbitView::of(camera));
    r->map->setCamera(camera);
}

/** Copies up to `capacity` points of a polyline to xy (x, y pairs) and its length to *count
 *  (may be NULL): the loamap_get_route / loamap_get_choreme contract. */
inline loamap_status copyPoints(const std::vector<glm::dvec2> &pts, double *xy, size_t capacity,
                                size_t *count) {
    if (!xy && capacity > 0) return invalid("NULL argument");
    if (count) *count = pts.size();
    for (size_t i = 0; i < pts.size() && i < capacity; ++i)
        xy[2 * i] = pts[i].x, xy[2 * i + 1] = pts[i].y;
    return LOAMAP_OK;
}

} // namespace loamap_capi
