// SPDX-License-Identifier: MIT
#include "Headless.h"

namespace loamap::tools {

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
