// SPDX-License-Identifier: MIT
// loamap-render: headless snapshots through the same path as the render tests.
#include "common/Args.h"
#include "common/Headless.h"
#include "common/Main.h"
#include "common/PackScene.h"

#include <loamap/TestScenes.h>

#include <algorithm>
#include <cstdio>
#include <optional>

using namespace loamap;

namespace {

constexpr const char* kUsage =
    "usage: loamap-render SCENE -o out.png [--width W] [--height H]\n"
    "                     [--look-at X,Y] [--distance M] [--pitch DEG] [--heading DEG]\n"
    "  SCENE     a built-in scene name (box) or a .loapack file\n"
    "  --loa N   which level of abstraction of a pack to draw (0 = buildings)\n"
    "  --look-at local metres (x east, y north); --distance metres from camera to it\n"
    "  --pitch   0 = horizontal, 90 = straight down; --heading 0 = north, clockwise\n";

Result<int> run(int argc, char** argv) {
    auto args = tools::Args::parse(argc, argv,
                                   {"output", "width", "height", "look-at", "distance", "pitch",
                                    "heading", "loa"},
                                   {"help"});
    if (!args) return tl::unexpected(args.error());
    if (args->has("help")) {
        std::fputs(kUsage, stdout);
        return 0;
    }
    if (args->positionals().size() != 1)
        return fail(ErrorCode::InvalidArgument, "expected one scene or pack\n" + std::string(kUsage));
    auto output = args->get("output");
    if (!output || output->empty()) return fail(ErrorCode::InvalidArgument, "missing -o out.png");
    auto width = args->integer("width", 1024);
    auto height = args->integer("height", 768);
    const std::string& scene = args->positionals()[0];
    const bool isPack = scene.size() > 8 && scene.ends_with(".loapack");
    std::optional<pack::PackReader> reader;
    glm::dvec3 frameTarget(0.0);
    double frameDistance = 150.0;
    if (isPack) {
        auto r = pack::PackReader::open(scene);
        if (!r) return tl::unexpected(r.error());
        reader.emplace(std::move(*r));
        const auto& b = reader->manifest().origin.boundsM;
        frameTarget = glm::dvec3(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), 0.0);
        frameDistance = 1.1 * std::max(b[2] - b[0], b[3] - b[1]);
    }
    auto distance = args->number("distance", frameDistance);
    auto pitch = args->number("pitch", 35.0);
    auto heading = args->number("heading", 30.0);
    for (const auto* r : {&distance, &pitch, &heading})
        if (!*r) return tl::unexpected(r->error());
    if (!width) return tl::unexpected(width.error());
    if (!height) return tl::unexpected(height.error());
    if (*distance <= 0) return fail(ErrorCode::InvalidArgument, "--distance must be positive");
    glm::dvec3 target = frameTarget;
    if (args->has("look-at")) {
        auto xy = args->numbers("look-at", 2);
        if (!xy) return tl::unexpected(xy.error());
        target = glm::dvec3((*xy)[0], (*xy)[1], 0.0);
    }

    MeshData mesh;
    int badTiles = 0;
    if (isPack) {
        auto loa = args->integer("loa", 0);
        if (!loa || *loa < 0) return fail(ErrorCode::InvalidArgument, "--loa must be a non-negative integer");
        auto m = tools::loadPackLoa(*reader, std::uint32_t(*loa), badTiles);
        if (!m) return tl::unexpected(m.error());
        mesh = std::move(*m);
    } else if (!scenes::builtinScene(scene, mesh))
        return fail(ErrorCode::InvalidArgument, "not a built-in scene (packs come with the runtime issue)",
                    scene);

    auto headless = tools::Headless::create(*width, *height);
    if (!headless) return tl::unexpected(headless.error());
    headless->renderer->addMesh(mesh);
    const Camera camera = Camera::lookAt(target, *distance, *pitch, *heading);
    tools::Image image = headless->renderFrame(camera);
    if (auto w = tools::writePng(*output, image); !w) return tl::unexpected(w.error());
    if (badTiles > 0)
        return fail(ErrorCode::Checksum, std::to_string(badTiles) + " tile(s) failed validation and were skipped", scene);
    std::fprintf(stderr, "loamap-render: %s (%dx%d, %s via EGL %s) -> %s\n", scene.c_str(), *width,
                 *height, headless->context.rendererString().c_str(),
                 platform::eglPlatformName(headless->context.platform()), output->c_str());
    return 0;
}

} // namespace

int main(int argc, char** argv) { return tools::runTool("loamap-render", run, argc, argv); }
