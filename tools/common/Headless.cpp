// SPDX-License-Identifier: MIT
#include "Headless.h"

#include <loamap/testing/GlFrame.h>

namespace loamap::tools {

namespace {
Headless *gProcessHeadless = nullptr; // reachable to the end, so leak checkers see it in use
} // namespace

Result<Headless *> Headless::forProcess(int width, int height) {
    if (gProcessHeadless)
        return fail(ErrorCode::InvalidArgument, "one process-lifetime context per process");
    auto h = create(width, height);
    if (!h) return tl::unexpected(h.error());
    gProcessHeadless = new Headless(std::move(*h)); // process lifetime, on purpose (see the header)
    return gProcessHeadless;
}

Result<Headless> Headless::create(int width, int height) {
    platform::EglContextOptions options;
    options.width = width;
    options.height = height;
    auto context = platform::EglContext::create(options);
    if (!context) return tl::unexpected(context.error());
    auto renderer = Renderer::create();
    if (!renderer) return tl::unexpected(renderer.error());
    return Headless{std::move(*context), std::move(*renderer)};
}

Result<void> Headless::replaceContext() {
    testing::withContextGone([&] { renderer.reset(); });
    if (auto ok = context.replaceContext(); !ok) return ok;
    auto made = Renderer::create();
    if (!made) return tl::unexpected(made.error());
    renderer = std::move(*made);
    return {};
}

Image Headless::renderFrame(const Camera &camera) {
    context.bindTarget();
    renderer->render(camera, context.width(), context.height());
    Image img;
    img.width = context.width();
    img.height = context.height();
    img.rgba = context.readRgba();
    return img;
}

} // namespace loamap::tools
