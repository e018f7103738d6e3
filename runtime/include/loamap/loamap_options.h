/* SPDX-License-Identifier: MIT */
/*
 * loamap C API: every option of a renderer as JSON, and style documents (included by
 * loamap.h). The keys are those of docs/style.md: objects nest along a key's dots
 * ({"labels": {"size_px": 18}}; a dotted key may also stand flat, {"labels.size_px": 18}),
 * enums are names ("birdseye"), colours "#rrggbb", "#rrggbbaa" or [r, g, b(, a)] in 0..1,
 * optional values take null for "unset". The same rules as loamap.h: nothing throws, the
 * renderer's thread only, loamap_last_error() holds the message of a failure.
 */
#ifndef LOAMAP_OPTIONS_H
#define LOAMAP_OPTIONS_H

#include "loamap.h" /* the status codes and the renderer handle */

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Sets the options `json` names (a partial document changes only the keys it holds), checked
 *  as the C++ MapRenderer::setOptions checks them. On failure nothing changes; the message
 *  names the key and the problem ("'style.kinds.water': expected a colour ..."), and is
 *  written to `err` (NUL-terminated, cut to err_len - 1 bytes; err may be NULL) and to
 *  loamap_last_error(). */
loamap_status loamap_set_options_json(loamap_renderer *r, const char *json, char *err,
                                      size_t err_len);
/** Every option of the renderer as one JSON document (NUL-terminated): *needed (may be NULL)
 *  receives its size in bytes with the NUL. It is written to `buf` when `capacity` >= that;
 *  a smaller `capacity` writes nothing and returns LOAMAP_ERROR_INVALID_ARGUMENT. buf may be
 *  NULL with capacity 0 to ask for the size only (LOAMAP_OK). */
loamap_status loamap_get_options_json(const loamap_renderer *r, char *buf, size_t capacity,
                                      size_t *needed);
/** Applies a style document (docs/style.md: the style keys only), or a built-in style by name:
 *  "day" (the defaults) or "night". Errors as loamap_set_options_json. */
loamap_status loamap_set_style_json(loamap_renderer *r, const char *json_or_name, char *err,
                                    size_t err_len);

#ifdef __cplusplus
}
#endif

#endif
