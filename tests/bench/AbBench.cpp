// SPDX-License-Identifier: MIT
#include "AbBench.h"

#include "Interleaved.h"

#include <loamap/MapRenderer.h>
#include <loamap/StyleJson.h>
#include <loamap/testing/RendererInspector.h>

#include <GLES3/gl3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace loamap::bench {

Result<int> runAbBench(std::shared_ptr<const pack::PackReader> pack, const tools::View &view,
                       int frames, const std::string &json) {
    MapOptions b = view.options;
    if (auto ok = applyOptionsJson(json, b); !ok)
        return fail(ErrorCode::InvalidArgument, "--ab: " + ok.error().message);
    auto made = tools::Headless::forProcess(view.width, view.height);
    if (!made) return tl::unexpected(made.error());
    tools::Headless *headless = *made;
    std::unique_ptr<MapRenderer> maps[2];
    for (int k = 0; k < 2; ++k) {
        auto map = MapRenderer::create(pack, k == 0 ? view.options : b);
        if (!map) return tl::unexpected(map.error());
        maps[k] = std::move(*map);
    }
    const InterleavedRun run = interleave(*headless, {maps[0].get(), maps[1].get()}, view, frames);
    const double a = medianOf(run.ms[0]), bm = medianOf(run.ms[1]);
    std::printf("{\"pack\": \"%s\", \"width\": %d, \"height\": %d, \"frames\": %d, "
                "\"renderer\": \"%s\",\n \"frame_ms_median_a\": %.3f, \"frame_ms_median_b\": %.3f, "
                "\"b_over_a\": %.3f}\n",
                pack->path().c_str(), view.width, view.height, frames,
                headless->context.rendererString().c_str(), a, bm, bm / a);
    return 0;
}

} // namespace loamap::bench
