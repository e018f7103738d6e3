// SPDX-License-Identifier: MIT
#include "AbBench.h"

#include "common/Headless.h"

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
    using Clock = std::chrono::steady_clock;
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
    std::vector<double> times[2];
    for (int i = -1; i < frames; ++i)
        for (int k = 0; k < 2; ++k) {
            maps[k]->setCamera(view.camera.orbit(360.0 * std::max(i, 0) / frames));
            headless->context.bindTarget();
            if (i < 0) {
                testing::inspect(*maps[k]).renderComplete(view.width, view.height);
                continue;
            }
            const auto t0 = Clock::now();
            maps[k]->render(view.width, view.height);
            glFinish();
            times[k].push_back(
                std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        }
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    };
    const double a = median(times[0]), bm = median(times[1]);
    std::printf("{\"pack\": \"%s\", \"width\": %d, \"height\": %d, \"frames\": %d, "
                "\"renderer\": \"%s\",\n \"frame_ms_median_a\": %.3f, \"frame_ms_median_b\": %.3f, "
                "\"b_over_a\": %.3f}\n",
                pack->path().c_str(), view.width, view.height, frames,
                headless->context.rendererString().c_str(), a, bm, bm / a);
    return 0;
}

} // namespace loamap::bench
