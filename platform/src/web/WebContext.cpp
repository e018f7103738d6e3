// SPDX-License-Identifier: MIT
// The browser's GL context (docs/web.md): a WebGL 2 context on a page's canvas, made current
// for the C API's calls. WebGL 2 is OpenGL ES 3.0: the runtime draws into it as into EGL's.
#include <loamap/loamap.h>

#include <cstdint>
#include <emscripten/em_js.h>
#include <emscripten/html5.h>

namespace {
EMSCRIPTEN_WEBGL_CONTEXT_HANDLE gContext = 0;

// A streamed pack's read, handed to the page (loamap-web.js: Module.loamapRead answers it with
// loamap_read_done, at once from the bytes it holds or when its fetch with a Range header ends).
// Offsets as doubles: exact below 2^53 bytes.
EM_JS(void, loamapWebRead, (int stream, double offset, double length, loamap_read *read),
      { Module.loamapRead(stream, offset, length, read); });

void readThroughPage(void *user, uint64_t offset, uint64_t length, loamap_read *read) {
    loamapWebRead(int(reinterpret_cast<std::intptr_t>(user)), double(offset), double(length), read);
}
} // namespace

extern "C" {

/** Creates a WebGL 2 context on the canvas `selector` names ("#map") and makes it current;
 *  0 on success, else the (negative) EMSCRIPTEN_RESULT of the failing call. `preserve`
 *  keeps the drawing buffer after the frame is shown (a test reading the canvas with
 *  toDataURL needs it); without it the browser may swap buffers instead of copying one. */
EMSCRIPTEN_KEEPALIVE int loamap_web_context(const char *selector, int preserve) {
    EmscriptenWebGLContextAttributes a;
    emscripten_webgl_init_context_attributes(&a);
    a.majorVersion = 2;
    a.minorVersion = 0;
    a.alpha = false;
    a.depth = true;
    a.stencil = false;
    a.antialias = false; // the same pixels as the native EGL render
    a.preserveDrawingBuffer = preserve != 0;
    a.powerPreference = EM_WEBGL_POWER_PREFERENCE_DEFAULT;
    gContext = emscripten_webgl_create_context(selector, &a);
    if (gContext <= 0) return int(gContext) < 0 ? int(gContext) : -1;
    return int(emscripten_webgl_make_context_current(gContext));
}

/** Opens a pack the page streams (`stream`: the page's number for it, passed back to
 *  Module.loamapRead): loamap_pack_open_stream with the page's fetches behind it. The header and
 *  manifest reads must be answered at once (the page fetched them first: a page cannot wait). */
EMSCRIPTEN_KEEPALIVE loamap_status loamap_web_pack_open_stream(int stream, const char *name,
                                                               loamap_pack **out) {
    return loamap_pack_open_stream(readThroughPage, reinterpret_cast<void *>(std::intptr_t(stream)),
                                   name, 1.0, out);
}

/** Destroys the context loamap_web_context made (after the renderer is destroyed). */
EMSCRIPTEN_KEEPALIVE void loamap_web_release() {
    if (gContext > 0) emscripten_webgl_destroy_context(gContext);
    gContext = 0;
}
}
