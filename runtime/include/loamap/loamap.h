/* SPDX-License-Identifier: MIT */
/*
 * loamap C API: for Java/Kotlin (JNI), Swift and other hosts. Nothing throws across it; every
 * call returns a status, and loamap_last_error() gives the message of the last failure on the
 * calling thread. The application owns the GL ES 3 context and the framebuffer.
 *
 * Thread rules:
 *  - A loamap_renderer belongs to one thread, the one whose GL ES 3 context is current when it
 *    is created: every call taking it (gestures and loamap_update included) runs there, and
 *    loamap_render draws into the framebuffer bound on that thread. Post input events to that
 *    thread (Android: GLSurfaceView.queueEvent; iOS: the GLKView/MTKView delegate's thread).
 *  - A loamap_pack may be opened on any thread and handed over; it is read-only once open, and
 *    several renderers (one per context) may share it. Destroy it after its renderers.
 *  - loamap_last_error() is per thread. The renderer's own worker threads decode tiles and
 *    never call into the app: the C API has no callbacks.
 *  - Between loamap_context_lost and loamap_context_restored no call makes GL calls, so they may
 *    run on that thread while no context is current; loamap_context_restored runs with the new
 *    context current on it.
 *
 * An app's life (docs/embedding.md): when the OS takes the GL context (Android: onPause with the
 * surface destroyed, or EGL_CONTEXT_LOST; WebGL: webglcontextlost) call loamap_context_lost; once
 * a new context is current (onSurfaceCreated, webglcontextrestored) loamap_context_restored. On
 * memory pressure (onTrimMemory) loamap_trim_memory.
 *
 * Frame loop (docs/embedding.md): on input, call the gesture functions; then once per display
 * refresh call loamap_update(r, dt) and, only when it returns 1, loamap_render_frame(r). An idle
 * map returns 0 and draws nothing.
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
/** The library's version, "MAJOR.MINOR.PATCH". */
const char *loamap_version(void);

/** A pack streamed through the app's own I/O (HTTP, an asset store): the runtime asks for byte
 *  ranges and checks every one it uses (the manifest's and each tile's CRC-32); it has no
 *  network code of its own. The app answers each read once, now or later, on any thread,
 *  through loamap_read_done. */
typedef struct loamap_read loamap_read;
typedef void (*loamap_read_fn)(void *user, uint64_t offset, uint64_t length, loamap_read *read);
/** Answers a read: LOAMAP_OK with exactly the `size` == length bytes asked for (copied), or a
 *  failure status and a message (may be NULL), final for this read: retries are the app's. */
void loamap_read_done(loamap_read *read, loamap_status status, const uint8_t *bytes, size_t size,
                      const char *message);
/** Opens a pack through `read`: the header and the manifest now (waiting at most `timeout_s`
 *  for each), the tiles when frames need them. `user` goes to every read and must outlive the
 *  pack and its renderers; `name` (may be NULL) is used in messages. */
loamap_status loamap_pack_open_stream(loamap_read_fn read, void *user, const char *name,
                                      double timeout_s, loamap_pack **out);

/** Opens and validates a pack. *out receives the handle (NULL on failure). */
loamap_status loamap_pack_open(const char *path, loamap_pack **out);
/** Maps `length` bytes at `offset` of the open file `fd` as a pack: Android keeps the pack
 *  uncompressed in the APK and passes AAsset_openFileDescriptor64's fd, start and length. The
 *  fd may be closed after the call. `name` (may be NULL) is used in messages. */
loamap_status loamap_pack_open_fd(int fd, int64_t offset, int64_t length, const char *name,
                                  loamap_pack **out);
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

/** `mode`: a loamap_transition (an int: a host may pass anything; others are refused). */
loamap_status loamap_set_transition(loamap_renderer *r, int mode);

typedef enum loamap_view {
    LOAMAP_VIEW_PERSPECTIVE = 0,
    LOAMAP_VIEW_BIRDSEYE = 1,
    LOAMAP_VIEW_PEDESTRIAN = 2
} loamap_view;
/** Non-linear view mode; a change animates over `transition_s` seconds (0: immediate).
 *  bend_angle_deg <= 0 keeps the preset: bird's-eye bends by the pitch less a fifth of the
 *  vertical field of view, pedestrian by 60 degrees faded out from pitch 30 to 90. */
/** `mode`: a loamap_view (an int, like loamap_set_transition's). */
loamap_status loamap_set_view(loamap_renderer *r, int mode, double bend_angle_deg,
                              double transition_s);
/** Landmark enhancement on (1) or off (0); max_landmarks 1..64 (0 keeps the current). */
loamap_status loamap_set_landmarks(loamap_renderer *r, int enabled, int max_landmarks);
loamap_status loamap_set_snap(loamap_renderer *r, int snap);
loamap_status loamap_set_memory_budget(loamap_renderer *r, size_t gpu_bytes, size_t cpu_bytes);

/* Navigation focus. Local metres are the pack's ENU frame (x east, y north), as
 * in loamap-inspect --json. */

/** Draws a route given as `count` (>= 2) latitude/longitude pairs (degrees, WGS84:
 *  lat_lon[2i], lat_lon[2i+1]), e.g. an external router's geometry, with its corridor and
 *  destination lenses. Replaces any route. INVALID_ARGUMENT (see loamap_last_error) for
 *  fewer than 2 points, a value out of range, or a point more than 1 km outside the pack. */
loamap_status loamap_set_route(loamap_renderer *r, const double *lat_lon, size_t count);
/** The same with local metres: xy[2i], xy[2i+1]. */
loamap_status loamap_set_route_enu(loamap_renderer *r, const double *xy, size_t count);
/** The shortest route on the pack's road network between two points (degrees), by car
 *  (one-way respected) or on foot (`walk` 1), set as the route. *length_m (may be NULL)
 *  receives its length. INVALID_ARGUMENT when an end is more than 500 m from a usable road or
 *  no path joins them; the route is then unchanged. */
loamap_status loamap_route_between(loamap_renderer *r, double from_lat, double from_lon,
                                   double to_lat, double to_lon, int walk, double *length_m);
loamap_status loamap_clear_route(loamap_renderer *r);
/** A maneuver of the route set (depart, turns, roundabouts, arrive): `type` "depart", "turn",
 *  "roundabout" or "arrive"; `modifier` "", "straight", "slight left", "left", "sharp left",
 *  "slight right", "right", "sharp right" or "uturn"; `street` the road taken (may be ""); the
 *  strings stay valid until the route changes. `distance_m` from the previous maneuver; x, y
 *  local metres; `exit` the roundabout's exit (1 = first). */
typedef struct loamap_maneuver {
    const char *type;
    const char *modifier;
    const char *street;
    double distance_m;
    double x_m, y_m;
    double turn_deg; /* left positive */
    uint32_t exit;
} loamap_maneuver;
/** How many maneuvers the route set has (0: no route). */
size_t loamap_maneuver_count(const loamap_renderer *r);
/** Maneuver `index` (< loamap_maneuver_count). */
loamap_status loamap_get_maneuver(const loamap_renderer *r, size_t index, loamap_maneuver *out);

/** A position fix, as from a phone's GPS about once a second: degrees WGS84, heading clockwise
 *  from north (NaN: unknown), speed, horizontal accuracy, and its time on the clock
 *  loamap_update advances (NaN: now). Between fixes the position is predicted from speed and
 *  heading and eased towards each new fix; a fix older than 5 s shows as stale. A fix outside
 *  the pack is accepted. Each fix is matched to the route (loamap_route_progress). */
loamap_status loamap_set_location(loamap_renderer *r, double lat_deg, double lon_deg,
                                  double heading_deg, double speed_mps, double accuracy_m,
                                  double time_s);
/** The same at local metres (x east, y north of the pack's origin). */
loamap_status loamap_set_location_enu(loamap_renderer *r, double x_m, double y_m,
                                      double heading_deg, double speed_mps, double accuracy_m,
                                      double time_s);
loamap_status loamap_clear_location(loamap_renderer *r);
/** The route set, in local metres: *count receives its point count; up to `capacity` points
 *  are written to xy (xy[2i], xy[2i+1]; xy may be NULL with capacity 0). */
loamap_status loamap_get_route(const loamap_renderer *r, double *xy, size_t capacity,
                               size_t *count);
/** Where the user is shown now: *valid 0 when no fix was given; local metres, heading (NaN:
 *  unknown), *stale 1 when the last fix is older than 5 s. Any pointer but r may be NULL. */
loamap_status loamap_get_location(const loamap_renderer *r, int *valid, double *x_m, double *y_m,
                                  double *heading_deg, int *stale);
typedef enum loamap_follow_mode {
    LOAMAP_FOLLOW_OFF = 0,
    LOAMAP_FOLLOW_NORTH_UP = 1,
    LOAMAP_FOLLOW_COURSE_UP = 2 /* the camera faces the way the user moves (or the route's) */
} loamap_follow_mode;
/** The camera follows the location (loamap_update moves it): the position drawn at the
 *  viewport's horizontal centre and `offset_y` down it (0..1; <= 0 keeps it, default 0.7),
 *  `distance_m` away at rest (<= 0 keeps it, default 400), zooming out with speed (up to 2.5x
 *  at 22.5 m/s), at `pitch_deg` (<= 0 keeps it, default 50). Any gesture leaves follow mode;
 *  loamap_recenter returns to it. */
loamap_status loamap_set_follow(loamap_renderer *r, int mode, double distance_m, double pitch_deg,
                                double offset_y);
loamap_status loamap_recenter(loamap_renderer *r);
/** The progress along the route set, from the fixes matched to it. */
typedef struct loamap_progress {
    int valid;          /* a route and a fix */
    double travelled_m; /* along the route */
    double remaining_m;
    int next_maneuver; /* index (loamap_get_maneuver), -1: none left */
    double to_next_m;
    int off_route; /* the last 3 fixes lay beyond max(25 m, twice their accuracy) */
} loamap_progress;
loamap_status loamap_route_progress(const loamap_renderer *r, loamap_progress *out);

/** The route corridor: on (1) or off (0), its half-width in metres (<= 0 keeps it). */
loamap_status loamap_set_corridor(loamap_renderer *r, int enabled, double half_width_m);
/** Wayfinding choremes: on (1), the route fades into its schematic (legs at multiples of 45
 *  degrees between its turns, rounded corners) from where the blocks take over to twice as
 *  far; off (0, the default): the route as it is at every distance. */
loamap_status loamap_set_choremes(loamap_renderer *r, int enabled);
/** The route's choreme, in local metres, as loamap_get_route gives the route: *count receives
 *  its point count (0: no route), up to `capacity` points go to xy. */
loamap_status loamap_get_choreme(const loamap_renderer *r, double *xy, size_t capacity,
                                 size_t *count);

/** Depth cues (loamap_depth_cues): none (the default), the contact shade alone (walls darker at
 *  their foot; no extra pass, for low-end GPUs), or sun shadows from a depth map fitted to
 *  the view with the contact shade (blocks, landmarks and terrain cast and receive). */
typedef enum loamap_depth_cues {
    LOAMAP_DEPTH_CUES_OFF = 0,
    LOAMAP_DEPTH_CUES_CONTACT = 1,
    LOAMAP_DEPTH_CUES_SHADOWS = 2
} loamap_depth_cues;
loamap_status loamap_set_depth_cues(loamap_renderer *r, int cues);

typedef enum loamap_lens_shape {
    LOAMAP_LENS_CIRCLE = 0,  /* centre, radius */
    LOAMAP_LENS_POLYGON = 1, /* points (a ring) */
    LOAMAP_LENS_POLYLINE = 2 /* points buffered to radius on each side */
} loamap_lens_shape;

/** A generalization lens: where `loa` replaces the LOA the distance picks. */
typedef struct loamap_lens {
    int shape;                 /* a loamap_lens_shape (an int: hosts may pass anything) */
    int follow_look_at;        /* 1: the shape is relative to the camera's look-at point; 2: to the
                                  user's position, offset_x to its right and offset_y ahead */
    double centre_x, centre_y; /* circle centre (local metres) */
    double radius_m;           /* circle radius / polyline half-width */
    const double *points_xy;   /* polygon / polyline: point_count x, y pairs (copied) */
    size_t point_count;
    double offset_x, offset_y; /* moves the whole shape (cheap: no re-rasterization) */
    uint32_t loa;
    int priority;  /* overlapping lenses: the higher wins (the route corridor is 1000) */
    double soft_m; /* soft edge width, 0 = hard */
} loamap_lens;

/** Adds a lens (at most 8, the route's included); *id receives its id. */
loamap_status loamap_add_lens(loamap_renderer *r, const loamap_lens *lens, uint32_t *id);
loamap_status loamap_update_lens(loamap_renderer *r, uint32_t id, const loamap_lens *lens);
loamap_status loamap_remove_lens(loamap_renderer *r, uint32_t id);
/** Lens edges cut whole features (0, default: buildings follow their block) or fragments (1). */
loamap_status loamap_set_lens_cut(loamap_renderer *r, int per_fragment);

typedef enum loamap_lod_reference {
    LOAMAP_LOD_EYE = 0,  /* LOA distances from the camera */
    LOAMAP_LOD_FOCUS = 1 /* from the focus point: detail stays around it whatever the pitch */
} loamap_lod_reference;
/** Where LOA distances are measured from; focus_xyz (local metres, may be NULL: the camera's
 *  look-at) is e.g. the car's GPS position. */
loamap_status loamap_set_lod_reference(loamap_renderer *r, int reference /* loamap_lod_reference */,
                                       const double *focus_xyz);

/** Task-adaptive landmarks: landmark `index` (loamap-inspect --json's landmark order) on or
 *  off, and its weight, d_start and d_end (NAN keeps the pack's value). Landmarks near the
 *  route's turns rank first unless `route_boost_m` (set with loamap_set_route_boost) is 0. */
loamap_status loamap_set_landmark(loamap_renderer *r, uint32_t index, int enabled, double weight,
                                  double d_start_m, double d_end_m);
loamap_status loamap_set_route_boost(loamap_renderer *r, double route_boost_m);

/** Labels: on (1) or off (0); glyph size in CSS pixels (<= 0 keeps it, 14 by
 *  default) and the framebuffer's device pixel ratio (<= 0 keeps it). */
loamap_status loamap_set_labels(loamap_renderer *r, int enabled, double size_px,
                                double device_pixel_ratio);

/** The label style: fill and halo colours (RGBA, 0..1; NULL keeps each) and the halo width in
 *  CSS pixels (< 0 keeps it). */
loamap_status loamap_set_label_style(loamap_renderer *r, const float *fill_rgba,
                                     const float *halo_rgba, double halo_px);

/* ---- Frame loop and gestures ------------------------------------------------
 * Pixels are the framebuffer's (x right, y down from the top left), the same as loamap_render's
 * width and height; on a high-density screen multiply the toolkit's points by pixel_ratio. */

/** The framebuffer's size in pixels and its device pixel ratio (labels scale with it). */
loamap_status loamap_resize(loamap_renderer *r, int width_px, int height_px, double pixel_ratio);

/** Advances the app clock by dt_s seconds and every animation with it (flights, flings, tours,
 *  view switches, landmark displacement, label fades, the snap at rest). Returns 1 when a frame
 *  should be drawn (something moved, changed or is still loading), 0 when the map is idle (or
 *  on a NULL renderer or a negative dt). */
int loamap_update(loamap_renderer *r, double dt_s);
/** What the last loamap_update returned, without advancing the clock. */
int loamap_needs_frame(const loamap_renderer *r);
/** loamap_render at the size given to loamap_resize. */
loamap_status loamap_render_frame(loamap_renderer *r, int *complete);

/** One-finger or mouse pan: the ground point (roof, terrain) under the finger stays under it,
 *  in every view mode. pan_end flings when the finger was moving as it lifted. */
loamap_status loamap_pan_begin(loamap_renderer *r, double x_px, double y_px);
loamap_status loamap_pan_move(loamap_renderer *r, double x_px, double y_px);
loamap_status loamap_pan_end(loamap_renderer *r);
/** Distance / factor (> 1 zooms in) keeping the point under (x, y) where it is: wheel, pinch. */
loamap_status loamap_zoom_at(loamap_renderer *r, double x_px, double y_px, double factor);
/** Turns (heading, clockwise) and tilts (pitch) about the look-at point. */
loamap_status loamap_rotate(loamap_renderer *r, double delta_heading_deg);
/** The point of the drawn map under pixel (x, y) of the loamap_resize viewport (y down), in
 *  local metres, through the view's bend (z_m may be NULL). INVALID_ARGUMENT where the pixel
 *  shows the sky. */
loamap_status loamap_ground_at(loamap_renderer *r, double x_px, double y_px, double *x_m,
                               double *y_m, double *z_m);
loamap_status loamap_tilt(loamap_renderer *r, double delta_pitch_deg);
/** Eases to a look-at view over `seconds` (a long flight rises on the way). */
loamap_status loamap_fly_to(loamap_renderer *r, double x_m, double y_m, double distance_m,
                            double pitch_deg, double heading_deg, double seconds);
/** Stops a fling or flight. */
loamap_status loamap_stop_animation(loamap_renderer *r);
/** The controller's view: look-at (local metres), distance, pitch, heading. NULLs skipped. */
loamap_status loamap_get_view(const loamap_renderer *r, double *x_m, double *y_m,
                              double *distance_m, double *pitch_deg, double *heading_deg);
/** Gesture limits (defaults: distance 1 m .. 1000 km, pitch 0 .. 90). */
loamap_status loamap_set_camera_limits(loamap_renderer *r, double min_distance_m,
                                       double max_distance_m, double min_pitch_deg,
                                       double max_pitch_deg);

/** Draws one frame into the bound framebuffer. *complete (may be NULL) is 1 when every
 *  needed tile was drawn; keep calling render while it is 0 (tiles stream in). */
loamap_status loamap_render(loamap_renderer *r, int width, int height, int *complete);
/** Shows `pack` with the renderer's own in the same frame (a neighbouring region, made with
 *  `loamap-pack --bbox` on the next box of the same input): drawn from the same camera in its
 *  own local frame. The renderer's first pack stays the frame of reference (camera in local
 *  metres, routes, markers, lenses, picks). *id (may be NULL) is for loamap_remove_pack; the
 *  renderer keeps the pack, its handle may be destroyed. */
loamap_status loamap_add_pack(loamap_renderer *r, const loamap_pack *pack, uint32_t *id);
/** Stops showing a pack loamap_add_pack added (LOAMAP_ERROR_INVALID_ARGUMENT for another id). */
loamap_status loamap_remove_pack(loamap_renderer *r, uint32_t id);

/** A folder of region packs (REGION.loapack), loamap::PackStore: shown on a renderer as its
 *  camera needs them, replaced between frames, within a disk budget (docs/embedding.md). 0 for
 *  `disk_budget_bytes` or `reach_m` takes the defaults (4 GiB, 10 km). */
typedef struct loamap_store loamap_store;
loamap_status loamap_store_open(const char *folder, uint64_t disk_budget_bytes, double reach_m,
                                loamap_store **out);
void loamap_store_destroy(loamap_store *s);
/** Checks that `bytes` are a pack and puts them in the folder as `region` (a rename over the
 *  old file), removing the regions shown least recently to stay within the budget. Any thread,
 *  one install at a time. */
loamap_status loamap_store_install(loamap_store *s, const char *region, const uint8_t *bytes,
                                   size_t size);
/** Between frames, on the renderer's thread: shows the regions within reach of its look-at,
 *  swaps in those installed since, drops those out of reach. *changed (may be NULL): 1 when the
 *  packs shown changed. Destroy the store after its renderers. */
loamap_status loamap_store_sync(loamap_store *s, loamap_renderer *r, int *changed);

/** The GL context is gone: forgets every GL object without calling GL (the camera, route,
 *  markers, lenses, options and navigation stay). Until loamap_context_restored, loamap_render
 *  fails (LOAMAP_ERROR_ENVIRONMENT), loamap_update and loamap_needs_frame return 0 and picks
 *  find nothing. */
loamap_status loamap_context_lost(loamap_renderer *r);
/** A new context is current: makes the GL objects again; tiles decode again as frames need
 *  them, and the next complete frame is the one the lost context would have drawn. */
loamap_status loamap_context_restored(loamap_renderer *r);
/** Memory pressure: the tile caches (GPU and CPU) keep half (LIGHT), a quarter (MODERATE) or
 *  none (COMPLETE, which also drops the drape and the sun's map) of what they hold; the stepped
 *  terrain meshes go at every level. Frames stay correct and refill what they need. */
#define LOAMAP_TRIM_LIGHT 1
#define LOAMAP_TRIM_MODERATE 2
#define LOAMAP_TRIM_COMPLETE 3
loamap_status loamap_trim_memory(loamap_renderer *r, int level);

/** Feature id under pixel (x, y) (y down from the top), 0 for nothing; ids match
 *  `loamap-inspect --json`. LOAMAP_PICK_LOCATION where the user's position is drawn. */
#define LOAMAP_PICK_LOCATION 0xFFFFFFFEu
loamap_status loamap_pick(loamap_renderer *r, int x, int y, int width, int height, uint32_t *id);

#ifdef __cplusplus
}
#endif

/* Map content: markers, picks that say what they hit, feature and POI records, attribution. */
#include "loamap_content.h"
#include "loamap_options.h" /* every option as JSON, style documents */

#endif
