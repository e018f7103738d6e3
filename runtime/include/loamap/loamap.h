/* SPDX-License-Identifier: MIT */
/*
 * loamap C API: for Java/Kotlin (JNI), Swift and other hosts. Nothing throws across it; every
 * call returns a status, and loamap_last_error() gives the message of the last failure on the
 * calling thread. The application owns the GL ES 3 context and the framebuffer: renderer
 * calls must run on the thread whose context is current, and draw into the bound framebuffer.
 */
#ifndef LOAMAP_H
#define LOAMAP_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct loamap_pack loamap_pack;
typedef struct loamap_renderer loamap_renderer;

typedef enum loamap_status {
    LOAMAP_OK = 0,
    LOAMAP_ERROR_IO = 1,
    LOAMAP_ERROR_INVALID_ARGUMENT = 2,
    LOAMAP_ERROR_BAD_FORMAT = 3,
    LOAMAP_ERROR_TRUNCATED = 4,
    LOAMAP_ERROR_VERSION = 5,
    LOAMAP_ERROR_CHECKSUM = 6,
    LOAMAP_ERROR_ENVIRONMENT = 7,
    LOAMAP_ERROR_SHADER = 8,
    LOAMAP_ERROR_UNSUPPORTED = 9,
    LOAMAP_ERROR_INTERNAL = 10
} loamap_status;

typedef enum loamap_transition {
    LOAMAP_TRANSITION_ALPHA = 0,
    LOAMAP_TRANSITION_VERTICAL = 1
} loamap_transition;

/** Message of the last failed call on this thread ("" when none). Valid until the next call. */
const char *loamap_last_error(void);

/** Opens and validates a pack. *out receives the handle (NULL on failure). */
loamap_status loamap_pack_open(const char *path, loamap_pack **out);
/** Number of LOAs and the pack origin (WGS84 degrees). Any out pointer may be NULL. */
loamap_status loamap_pack_info(const loamap_pack *pack, uint32_t *loa_count, double *origin_lat,
                               double *origin_lon);
void loamap_pack_destroy(loamap_pack *pack);

/** Creates a renderer for `pack` (which may be destroyed afterwards: the renderer keeps what it
 *  needs). Needs a current GL ES 3 context. */
loamap_status loamap_renderer_create(const loamap_pack *pack, loamap_renderer **out);
void loamap_renderer_destroy(loamap_renderer *renderer);

/** Camera by local metres: look at (x, y) (x east, y north) from `distance_m`; pitch 0 looks
 *  horizontally, 90 straight down; heading 0 looks north, clockwise. */
loamap_status loamap_set_camera_look_at(loamap_renderer *r, double x_m, double y_m,
                                        double distance_m, double pitch_deg, double heading_deg);
/** Camera by local metres: eye and target points. */
loamap_status loamap_set_camera_enu(loamap_renderer *r, const double eye_m[3],
                                    const double target_m[3]);
/** Camera by latitude/longitude/altitude (WGS84 degrees, metres above the ellipsoid) of the
 *  eye, looking along pitch/heading. */
loamap_status loamap_set_camera_geodetic(loamap_renderer *r, double lat_deg, double lon_deg,
                                         double alt_m, double pitch_deg, double heading_deg);

loamap_status loamap_set_transition(loamap_renderer *r, loamap_transition mode);

typedef enum loamap_view {
    LOAMAP_VIEW_PERSPECTIVE = 0,
    LOAMAP_VIEW_BIRDSEYE = 1,
    LOAMAP_VIEW_PEDESTRIAN = 2
} loamap_view;
/** Non-linear view mode; a change animates over `transition_s` seconds (0: immediate).
 *  bend_angle_deg <= 0 keeps the preset (60 degrees, faded out by pitch). */
loamap_status loamap_set_view(loamap_renderer *r, loamap_view mode, double bend_angle_deg,
                              double transition_s);
/** Landmark enhancement on (1) or off (0); max_landmarks 1..64 (0 keeps the current). */
loamap_status loamap_set_landmarks(loamap_renderer *r, int enabled, int max_landmarks);
loamap_status loamap_set_snap(loamap_renderer *r, int snap);
loamap_status loamap_set_memory_budget(loamap_renderer *r, size_t gpu_bytes, size_t cpu_bytes);

/** Draws one frame into the bound framebuffer. *complete (may be NULL) is 1 when every
 *  needed tile was drawn; keep calling render while it is 0 (tiles stream in). */
loamap_status loamap_render(loamap_renderer *r, int width, int height, int *complete);
/** Feature id under pixel (x, y) (y down from the top), 0 for nothing; ids match
 *  `loamap-inspect --json`. */
loamap_status loamap_pick(loamap_renderer *r, int x, int y, int width, int height, uint32_t *id);

#ifdef __cplusplus
}
#endif

#endif
