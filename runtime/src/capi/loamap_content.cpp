// SPDX-License-Identifier: MIT
// The C API's map content (loamap_content.h) over MapRenderer's markers, hits and records.
#include "capi/CApi.h"

#include <loamap/Geodesy.h>

#include <algorithm>
#include <cmath>

using namespace loamap_capi;

namespace {

loamap_status putMarker(loamap_renderer *r, bool update, uint32_t id, double lat, double lon,
                        const uint8_t *rgba, int w, int h, double ax, double ay, const char *text,
                        int priority, uint32_t flags) {
    if (!r) return invalid("renderer is NULL");
    if (w < 0 || h < 0 || (w * h > 0 && !rgba)) return invalid("marker: no image pixels");
    if (!(std::abs(lat) <= 90.0 && std::abs(lon) <= 180.0))
        return invalid("marker: latitude or longitude out of range");
    if ((flags & ~LOAMAP_MARKER_ALWAYS_ON_TOP) != 0) return invalid("marker: unknown flags");
    return guarded([&] {
        if (update) {
            const auto &ms = r->map->markers();
            if (std::none_of(ms.begin(), ms.end(), [&](auto &m) { return m.id == id; }))
                return invalid("marker: no marker with this id");
        }
        loamap::Marker m;
        m.id = id;
        const auto &o = r->origin;
        m.positionM =
            glm::dvec2(loamap::geodeticToEnu(o.latDeg, o.lonDeg, o.heightM, lat, lon, o.heightM));
        if (w > 0 && h > 0) m.rgba.assign(rgba, rgba + std::size_t(w) * std::size_t(h) * 4);
        m.width = w, m.height = h;
        m.anchor = glm::vec2(float(ax), float(ay));
        if (text) m.text = text;
        m.priority = priority;
        m.alwaysOnTop = (flags & LOAMAP_MARKER_ALWAYS_ON_TOP) != 0;
        auto s = r->map->setMarker(m);
        return s ? LOAMAP_OK : failWith(s.error());
    });
}

} // namespace

extern "C" {

loamap_status loamap_add_marker(loamap_renderer *r, uint32_t id, double lat, double lon,
                                const uint8_t *rgba, int w, int h, double ax, double ay,
                                const char *text, int priority, uint32_t flags) {
    return putMarker(r, false, id, lat, lon, rgba, w, h, ax, ay, text, priority, flags);
}

loamap_status loamap_update_marker(loamap_renderer *r, uint32_t id, double lat, double lon,
                                   const uint8_t *rgba, int w, int h, double ax, double ay,
                                   const char *text, int priority, uint32_t flags) {
    return putMarker(r, true, id, lat, lon, rgba, w, h, ax, ay, text, priority, flags);
}

loamap_status loamap_remove_marker(loamap_renderer *r, uint32_t id) {
    if (!r) return invalid("renderer is NULL");
    return guarded([&] {
        return r->map->removeMarker(id) ? LOAMAP_OK : invalid("marker: no marker with this id");
    });
}

loamap_status loamap_pick_hit(loamap_renderer *r, int x, int y, int width, int height,
                              loamap_hit *out) {
    if (!r || !out) return invalid("NULL argument");
    if (width <= 0 || height <= 0) return invalid("viewport size must be positive");
    return guarded([&] {
        const loamap::Hit h = r->map->hit(x, y, width, height);
        out->kind = int(h.kind), out->id = h.id, out->pack = h.pack;
        return LOAMAP_OK;
    });
}

size_t loamap_query_rect(loamap_renderer *r, int x0, int y0, int x1, int y1, uint32_t *ids,
                         size_t max) {
    return loamap_query_rect_in(r, 0, x0, y0, x1, y1, ids, max);
}

size_t loamap_query_rect_in(loamap_renderer *r, uint32_t pack, int x0, int y0, int x1, int y1,
                            uint32_t *ids, size_t max) {
    if (!r || (!ids && max > 0)) return (void)invalid("NULL argument"), 0;
    if (r->width <= 0 || r->height <= 0)
        return (void)invalid("no viewport: call loamap_resize first"), 0;
    size_t count = 0;
    guarded([&] {
        const auto found = r->map->queryRect(x0, y0, x1, y1, r->width, r->height, pack);
        for (std::size_t i = 0; i < found.size() && i < max; ++i)
            ids[i] = found[i];
        count = found.size();
        return LOAMAP_OK;
    });
    return count;
}

loamap_status loamap_feature_info(loamap_renderer *r, uint32_t id, loamap_feature_record *out) {
    return loamap_feature_info_in(r, 0, id, out);
}

loamap_status loamap_feature_info_in(loamap_renderer *r, uint32_t pack, uint32_t id,
                                     loamap_feature_record *out) {
    if (!r || !out) return invalid("NULL argument");
    return guarded([&] {
        const auto f = r->map->featureInfo(id, pack);
        if (!f) return invalid("no feature with this id in the pack");
        r->infoKind = f->kind, r->infoName = f->name, r->infoSource = f->sourceId;
        out->id = f->id;
        out->kind = r->infoKind.c_str();
        out->name = r->infoName.c_str();
        out->osm_id = f->osmId;
        out->source_id = r->infoSource.c_str();
        out->height_m = f->heightM, out->base_m = f->baseM;
        out->loa = f->loa, out->last_loa = f->lastLoa;
        out->landmark_level = f->landmarkLevel;
        out->lat_deg = f->latDeg, out->lon_deg = f->lonDeg;
        for (int k = 0; k < 4; ++k)
            out->bounds_m[k] = f->boundsM[std::size_t(k)];
        return LOAMAP_OK;
    });
}

size_t loamap_poi_count(const loamap_renderer *r) { return loamap_poi_count_in(r, 0); }

size_t loamap_poi_count_in(const loamap_renderer *r, uint32_t pack) {
    if (!r) return 0;
    try {
        const auto packs = r->map->packs();
        return pack < packs.size() ? packs[pack]->manifest().pois.size() : 0;
    } catch (...) { // (allocation failure): none told
        return 0;
    }
}

loamap_status loamap_poi_info(loamap_renderer *r, uint32_t index, loamap_poi_record *out) {
    return loamap_poi_info_in(r, 0, index, out);
}

loamap_status loamap_poi_info_in(loamap_renderer *r, uint32_t pack, uint32_t index,
                                 loamap_poi_record *out) {
    if (!r || !out) return invalid("NULL argument");
    return guarded([&] {
        const auto p = r->map->poiInfo(index, pack);
        if (!p) return invalid("POI index out of range");
        r->poiCategory = p->category, r->poiName = p->name, r->poiType = p->osmType;
        out->index = p->index;
        out->category = r->poiCategory.c_str();
        out->name = r->poiName.c_str();
        out->osm_id = p->osmId;
        out->osm_type = r->poiType.c_str();
        out->rank = p->rank;
        out->x_m = p->pointM.x, out->y_m = p->pointM.y, out->z_m = p->pointM.z;
        out->lat_deg = p->latDeg, out->lon_deg = p->lonDeg;
        return LOAMAP_OK;
    });
}

loamap_status loamap_set_pois(loamap_renderer *r, int enabled) {
    return withOptions(r, [&](loamap::MapOptions &o) { o.labels.pois = enabled != 0; });
}

const char *loamap_attribution(const loamap_renderer *r) {
    if (!r) return "";
    std::string text; // every pack's, so it changes when the packs shown change
    for (const loamap::pack::Notice &n : r->map->attribution())
        text += (text.empty() ? "" : "\n") + n.text;
    if (text != r->attribution) r->attribution = std::move(text);
    return r->attribution.c_str();
}

loamap_status loamap_set_attribution(loamap_renderer *r, int drawn) {
    return withOptions(r, [&](loamap::MapOptions &o) { o.labels.attribution = drawn != 0; });
}

} // extern "C"
