// SPDX-License-Identifier: MIT
#pragma once

#include "Gl.h"

namespace loamap::gl {

/** Name of a glGetError() value, e.g. "GL_INVALID_OPERATION". */
const char *errorName(GLenum error) noexcept;

/** Logs every pending GL error with `what` and `file:line`; returns true when there was one. */
bool reportErrors(const char *what, const char *file, int line) noexcept;

} // namespace loamap::gl

// Debug builds check glGetError() after the statement; release builds compile to nothing,
// because glGetError() forces a pipeline sync on tiled mobile GPUs.
#ifdef NDEBUG
#define LOAMAP_GL_CHECK(what) ((void)0)
#else
#define LOAMAP_GL_CHECK(what) ((void)::loamap::gl::reportErrors((what), __FILE__, __LINE__))
#endif
