// SPDX-License-Identifier: MIT
#include "GlCheck.h"

#include <cstdio>

namespace loamap::gl {

const char *errorName(GLenum error) noexcept {
    switch (error) {
    case GL_NO_ERROR:
        return "GL_NO_ERROR";
    case GL_INVALID_ENUM:
        return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
        return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
        return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
        return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
        return "GL_OUT_OF_MEMORY";
    default:
        return "GL_UNKNOWN_ERROR";
    }
}

bool reportErrors(const char *what, const char *file, int line) noexcept {
    bool any = false;
    // Bounded: a lost context can return errors forever.
    for (int i = 0; i < 16; ++i) {
        GLenum e = glGetError();
        if (e == GL_NO_ERROR) break;
        std::fprintf(stderr, "loamap: GL error %s after %s (%s:%d)\n", errorName(e), what, file,
                     line);
        any = true;
    }
    return any;
}

} // namespace loamap::gl
