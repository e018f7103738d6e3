// SPDX-License-Identifier: MIT
// The browser's GL context (docs/web.md): a WebGL 2 context on a page's canvas, made current
// for the C API's calls. WebGL 2 is OpenGL ES 3.0: the runtime draws into it as into EGL's.
#include <emscripten/html5.h>

namespace {
EMSCRIPTEN_WEBGL_CONTEXT_HANDLE gContext = 0;
}

extern "C" {

/** Creates a WebGL 2 context on the canvas `selector` names ("#map") and makes it current;
 *  0 on success, else the (negative) EMSCRIPTEN_RESULT of the failing call. */
EMSCRIPTEN_KEEPALIVE int loamap_web_context(const char *selector) {
    EmscriptenWebGLContextAttributes a;
    emscripten_webgl_init_context_attributes(&a);
    a.majorVersion = 2;
    a.minorVersion = 0;
    a.alpha = false;
    a.depth = true;
    a.stencil = false;
    a.antialias = false;            // the same pixels as the native EGL render
    a.preserveDrawingBuffer = true; // a test may read the canvas after the frame
    a.powerPreference = EM_WEBGL_POWER_PREFERENCE_DEFAULT;
    gContext = emscripten_webgl_create_context(selector, &a);
    if (gContext <= 0) return int(gContext) < 0 ? int(gContext) : -1;
    return int(emscripten_webgl_make_context_current(gContext));
}

/** Destroys the context loamap_web_context made (after the renderer is destroyed). */
EMSCRIPTEN_KEEPALIVE void loamap_web_release() {
    if (gContext > 0) emscripten_webgl_destroy_context(gContext);
    gContext = 0;
}
}
