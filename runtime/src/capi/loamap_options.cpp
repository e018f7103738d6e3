// SPDX-License-Identifier: MIT
// loamap_options.h: the renderer's options as JSON documents (loamap/StyleJson.h), and the
// route overlay's switches (corridor, choremes), checked by MapRenderer::setOptions like every
// other setter.
#include "capi/CApi.h"

#include <loamap/StyleJson.h>

#include <algorithm>
#include <cstring>

using namespace loamap_capi;

namespace {

// Copies the last error into the caller's buffer (cut to fit, always NUL-terminated).
loamap_status reported(loamap_status s, char *err, size_t errLen) {
    if (err && errLen > 0) {
        const std::size_t n = s == LOAMAP_OK ? 0 : std::min(tLastError.size(), errLen - 1);
        std::memcpy(err, tLastError.data(), n);
        err[n] = '\0';
    }
    return s;
}

// Applies `apply` to a copy of the renderer's options, then sets them (validated) or nothing.
template <typename F>
loamap_status setFromDocument(loamap_renderer *r, const char *text, char *err, size_t errLen,
                              F &&apply) {
    if (!r || !text) return reported(invalid("renderer or document is NULL"), err, errLen);
    loamap_status s = guarded([&] {
        loamap::MapOptions o = r->map->options();
        if (auto ok = apply(std::string_view(text), o); !ok) return failWith(ok.error());
        auto ok = r->map->setOptions(o);
        return ok ? LOAMAP_OK : failWith(ok.error());
    });
    return reported(s, err, errLen);
}

} // namespace

extern "C" {

loamap_status loamap_set_options_json(loamap_renderer *r, const char *json, char *err,
                                      size_t errLen) {
    return setFromDocument(r, json, err, errLen, [](std::string_view t, loamap::MapOptions &o) {
        return loamap::applyOptionsJson(t, o);
    });
}

loamap_status loamap_get_options_json(const loamap_renderer *r, char *buf, size_t capacity,
                                      size_t *needed) {
    if (!r || (!buf && capacity > 0)) return invalid("NULL argument");
    return guarded([&] {
        const std::string doc = loamap::optionsJson(r->map->options());
        if (needed) *needed = doc.size() + 1;
        if (!buf) return LOAMAP_OK; // the size only
        if (capacity < doc.size() + 1)
            return invalid(
                ("the options need " + std::to_string(doc.size() + 1) + " bytes").c_str());
        std::memcpy(buf, doc.c_str(), doc.size() + 1);
        return LOAMAP_OK;
    });
}

loamap_status loamap_set_style_json(loamap_renderer *r, const char *jsonOrName, char *err,
                                    size_t errLen) {
    return setFromDocument(
        r, jsonOrName, err, errLen, [](std::string_view t, loamap::MapOptions &o) {
            const std::size_t first = t.find_first_not_of(" \t\r\n");
            if (first != std::string_view::npos && t[first] == '{')
                return loamap::applyStyleJson(t, o);
            const auto builtin = loamap::builtinStyle(t);
            if (!builtin)
                return loamap::Result<void>(loamap::fail(
                    loamap::ErrorCode::InvalidArgument,
                    "style: '" + std::string(t) + "' is neither a JSON document nor day or night"));
            return loamap::applyStyleJson(*builtin, o);
        });
}

loamap_status loamap_set_corridor(loamap_renderer *r, int enabled, double halfWidthM) {
    return withOptions(r, [&](loamap::MapOptions &o) {
        o.route.corridor = enabled != 0;
        if (halfWidthM > 0.0) o.route.corridorHalfWidthM = halfWidthM;
    });
}

loamap_status loamap_set_choremes(loamap_renderer *r, int enabled) {
    return withOptions(r, [&](loamap::MapOptions &o) { o.route.choremes = enabled != 0; });
}

loamap_status loamap_set_depth_cues(loamap_renderer *r, int cues) {
    if (cues < LOAMAP_DEPTH_CUES_OFF || cues > LOAMAP_DEPTH_CUES_SHADOWS)
        return invalid("depth cues: LOAMAP_DEPTH_CUES_OFF, _CONTACT or _SHADOWS");
    return withOptions(r,
                       [&](loamap::MapOptions &o) { o.style.depthCues = loamap::DepthCues(cues); });
}

loamap_status loamap_get_choreme(const loamap_renderer *r, double *xy, size_t capacity,
                                 size_t *count) {
    if (!r) return invalid("NULL argument");
    return copyPoints(r->map->choreme().pointsM, xy, capacity, count);
}

} // extern "C"
