// SPDX-License-Identifier: MIT
// The headless render path shared by loamap-render, loamap-bench and the render tests.
#pragma once

#include "Png.h"

#include <loamap/Camera.h>
#include <loamap/platform/EglContext.h>
#include <loamap/testing/MeshRenderer.h>

#include <memory>

namespace loamap::tools {

/** An EGL context with an offscreen target plus a Renderer on it. */
struct Headless {
    platform::EglContext context;
    std::unique_ptr<Renderer> renderer;

    /** Creates both; `width` x `height` is the offscreen target size. */
    static Result<Headless> create(int width, int height);
    /** A context for the rest of the process, never torn down: the tools render until they
     *  exit, and tearing EGL down just before exit frees nothing the OS would not, while Mesa's
     *  teardown leaves blocks that LeakSanitizer cannot attribute (the ASan part of CI). */
    static Result<Headless *> forProcess(int width, int height);

    /** A new GL context in place of this one (EglContext::replaceContext), with a new
     *  Renderer; the old one's objects are forgotten without GL. */
    Result<void> replaceContext();

    /** Renders one frame with `camera` into the offscreen target and reads it back. */
    Image renderFrame(const Camera &camera);
};

} // namespace loamap::tools
