// SPDX-License-Identifier: MIT
// loamap-render: headless snapshots through the same path as the render tests.
#include "common/Args.h"
#include "common/Headless.h"

#include <loamap/TestScenes.h>

#include <cstdio>

using namespace loamap;

namespace {

constexpr const char* kUsage =
    "usage: loamap-render SCENE -o out.png [--width W] [--height H]\n"
    "                     [--look-at X,Y] [--distance M] [--pitch DEG] [--heading DEG]\n"
    "  SCENE     a built-in scene name (box)\n"
    "  --look-at local metres (x east, y north); --distance metres from camera to it\n"
    "  --pitch   0 = horizontal, 90 = straight down; --heading 0 = north, clockwise\n";

Result<void> run(int argc, char** argv) {
    auto args = tools::Args::parse(argc, argv,
                                   {"output", "width", "height", "look-at", "distance", "pitch",
                                    "heading"},
                                   {"help"});
    if (!args) return tl::unexpected(args.error());
    if (args->has("help")) {
        std::fputs(kUsage, stdout);
        return {};
    }
    if (args->positionals().size() != 1)
        return fail(ErrorCode::InvalidArgument, "expected one scene or pack\n" + std::string(kUsage));
    auto output = args->get("output");
    if (!output || output->empty()) return fail(ErrorCode::InvalidArgument, "missing -o out.png");
    auto width = args->integer("width", 1024);
    auto height = args->integer("height", 768);
    auto distance = args->number("distance", 150.0);
    auto pitch = args->number("pitch", 35.0);
    auto heading = args->number("heading", 30.0);
    for (const auto* r : {&distance, &pitch, &heading})
        if (!*r) return tl::unexpected(r->error());
    if (!width) return tl::unexpected(width.error());
    if (!height) return tl::unexpected(height.error());
    if (*distance <= 0) return fail(ErrorCode::InvalidArgument, "--distance must be positive");
    glm::dvec3 target(0.0);
    if (args->has("look-at")) {
        auto xy = args->numbers("look-at", 2);
        if (!xy) return tl::unexpected(xy.error());
        target = glm::dvec3((*xy)[0], (*xy)[1], 0.0);
    }

    const std::string& scene = args->positionals()[0];
    MeshData mesh;
    if (!scenes::builtinScene(scene, mesh))
        return fail(ErrorCode::InvalidArgument, "not a built-in scene (packs come with the runtime issue)",
                    scene);

    auto headless = tools::Headless::create(*width, *height);
    if (!headless) return tl::unexpected(headless.error());
    headless->renderer->addMesh(mesh);
    const Camera camera = Camera::lookAt(target, *distance, *pitch, *heading);
    tools::Image image = headless->renderFrame(camera);
    if (auto w = tools::writePng(*output, image); !w) return w;
    std::fprintf(stderr, "loamap-render: %s (%dx%d, %s via EGL %s) -> %s\n", scene.c_str(), *width,
                 *height, headless->context.rendererString().c_str(),
                 platform::eglPlatformName(headless->context.platform()), output->c_str());
    return {};
}

} // namespace

int main(int argc, char** argv) {
    auto r = run(argc, argv);
    if (!r) {
        std::fprintf(stderr, "loamap-render: error: %s\n", r.error().describe().c_str());
        return 1;
    }
    return 0;
}
