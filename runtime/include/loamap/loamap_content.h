/* SPDX-License-Identifier: MIT */
/*
 * loamap C API, map content (included by loamap.h): markers, what a pick hit, feature and POI
 * records, rectangle queries, attribution. Same rules as loamap.h: a status from every call,
 * loamap_last_error() for the message, the renderer's thread only.
 */
#ifndef LOAMAP_CONTENT_H
#define LOAMAP_CONTENT_H

#include "loamap.h" /* the status codes and the renderer handle */

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Markers: the app's own pins ---------------------------------------------------------- */
/** Drawn whatever it overlaps (else hidden where a marker of higher priority is). */
#define LOAMAP_MARKER_ALWAYS_ON_TOP 1u
/** Adds (or replaces, same id) a marker at lat/lon (degrees WGS84): `icon_rgba` is w x h RGBA
 *  pixels (premultiplied alpha, row 0 at the top, copied; at most 256 a side), drawn as CSS
 *  pixels (times the pixel ratio) with its point (anchor_x, anchor_y in 0..1 of the image, 0.5,
 *  1 for a pin's tip) on the position, upright through the view's bend and on the ground drawn
 *  there. `text` (may be NULL) is drawn below it from the pack's charset (ASCII and the
 *  Latin-1 letters the pack's names use).
 *  Markers are placed before every label, the highest `priority` first; labels and POIs keep
 *  clear of them. `id` below 2^30. INVALID_ARGUMENT names the problem. */
loamap_status loamap_add_marker(loamap_renderer *r, uint32_t id, double lat_deg, double lon_deg,
                                const uint8_t *icon_rgba, int w, int h, double anchor_x,
                                double anchor_y, const char *text, int priority, uint32_t flags);
/** The same for an existing marker (INVALID_ARGUMENT when there is none). */
loamap_status loamap_update_marker(loamap_renderer *r, uint32_t id, double lat_deg, double lon_deg,
                                   const uint8_t *icon_rgba, int w, int h, double anchor_x,
                                   double anchor_y, const char *text, int priority, uint32_t flags);
loamap_status loamap_remove_marker(loamap_renderer *r, uint32_t id);

/* ---- Picking --------------------------------------------------------------------------- */
typedef enum loamap_hit_kind {
    LOAMAP_HIT_NONE = 0,
    LOAMAP_HIT_FEATURE = 1, /* id: the feature (loamap_feature_info) */
    LOAMAP_HIT_MARKER = 2,  /* id: the marker's */
    LOAMAP_HIT_POI = 3,     /* id: the POI's index (loamap_poi_info) */
    LOAMAP_HIT_LOCATION = 4 /* the user's position (id 0) */
} loamap_hit_kind;
typedef struct loamap_hit {
    int kind; /* a loamap_hit_kind */
    uint32_t id;
    uint32_t pack; /* a feature's pack: 0 the renderer's first, then as loamap_add_pack added */
} loamap_hit;
/** What is drawn under pixel (x, y) (y down), topmost first: a marker, a POI's icon or name (as
 *  the last frame drew them), the user's position, else the feature of the id pass (as
 *  loamap_pick). */
loamap_status loamap_pick_hit(loamap_renderer *r, int x, int y, int width, int height,
                              loamap_hit *out);
/** The features drawn in the rectangle [x0, x1) x [y0, y1) of the viewport given to
 *  loamap_resize, from the id pass: up to `max` ids into `ids` (ascending; may be NULL with max
 *  0). Returns how many there are (more than `max` when they did not all fit); 0 on an error. */
size_t loamap_query_rect(loamap_renderer *r, int x0, int y0, int x1, int y1, uint32_t *ids,
                         size_t max);
/** The same for the features of pack `pack` (0 the renderer's first, then as loamap_add_pack
 *  added: loamap_hit.pack). */
size_t loamap_query_rect_in(loamap_renderer *r, uint32_t pack, int x0, int y0, int x1, int y1,
                            uint32_t *ids, size_t max);

/* ---- What the pack knows --------------------------------------------------------------- */
/** A feature's record. The strings stay valid until the next loamap_feature_info on `r`. */
typedef struct loamap_feature_record {
    uint32_t id;
    const char *kind;      /* "building", "block", "landmark", "road", "water", "green", ... */
    const char *name;      /* "" when none */
    int64_t osm_id;        /* ways positive, relations negative, 0 none */
    const char *source_id; /* "osm:way/1", "osm:relation/4", "osm:node/5", "cityjson" or "" */
    double height_m, base_m;
    uint32_t loa, last_loa;
    int landmark_level;      /* -1: not a landmark */
    double lat_deg, lon_deg; /* the footprint's centre */
    double bounds_m[4];      /* footprint x0, y0, x1, y1 (local metres of the first pack) */
} loamap_feature_record;
/** INVALID_ARGUMENT for an id the pack does not have. */
loamap_status loamap_feature_info(loamap_renderer *r, uint32_t id, loamap_feature_record *out);
/** The record of feature `id` of pack `pack` (loamap_hit.pack); another pack's footprint is
 *  carried into the first pack's frame. */
loamap_status loamap_feature_info_in(loamap_renderer *r, uint32_t pack, uint32_t id,
                                     loamap_feature_record *out);

/** A point of interest (loamap-inspect --pois). Strings valid until the next call on `r`. */
typedef struct loamap_poi_record {
    uint32_t index;
    const char *category; /* "restaurant", "pharmacy", "bus_stop", ... (docs/map-content.md) */
    const char *name;
    int64_t osm_id;
    const char *osm_type; /* "node", "way" or "relation" */
    uint32_t rank;        /* 0..255: prominence */
    double x_m, y_m, z_m; /* local metres, z the ground */
    double lat_deg, lon_deg;
} loamap_poi_record;
/** The first pack's POIs (loamap_poi_info); loamap_poi_count_in: pack `pack`'s (0 when there
 *  is no such pack). */
size_t loamap_poi_count(const loamap_renderer *r);
size_t loamap_poi_count_in(const loamap_renderer *r, uint32_t pack);
loamap_status loamap_poi_info(loamap_renderer *r, uint32_t index, loamap_poi_record *out);
/** POI `index` of pack `pack` (loamap_hit.pack), its point in the first pack's frame. */
loamap_status loamap_poi_info_in(loamap_renderer *r, uint32_t pack, uint32_t index,
                                 loamap_poi_record *out);
/** POIs drawn (1) or not (0). */
loamap_status loamap_set_pois(loamap_renderer *r, int enabled);

/** The packs' attribution: their sources' notices, each pack's once ("(c) OpenStreetMap
 *  contributors (ODbL)", the DEM's, the 3D model's, the icon font's), one per line; valid until
 *  the packs shown change (loamap_add_pack, loamap_remove_pack, a store's sync) or `r` is
 *  destroyed. The renderer draws them in the bottom-right corner unless
 *  loamap_set_attribution(r, 0): an app that does so must show them itself. */
const char *loamap_attribution(const loamap_renderer *r);
loamap_status loamap_set_attribution(loamap_renderer *r, int drawn);

#ifdef __cplusplus
}
#endif

#endif
