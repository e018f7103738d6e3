// SPDX-License-Identifier: MIT
// Two renderers drawing the same orbit frame by frame in turn, so a ratio of their medians is
// measured under the same machine load (the benchmarks that compare an option on and off).
#pragma once

#include "common/Headless.h"
#include "common/ViewArgs.h"

#include <loamap/MapRenderer.h>
#include <loamap/testing/RendererInspector.h>

#include <GLES3/gl3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <vector>

namespace loamap::bench {

struct InterleavedRun {
    std::array<std::vector<double>, 2> ms;        ///< each renderer's frame times
    std::array<std::vector<FrameStats>, 2> stats; ///< and their stats
};

/** `frames` views of the orbit about `view`'s camera, each drawn by maps[0] then maps[1] (timed
 *  to glFinish); before them, each renderer draws the first view complete, untimed. */
inline InterleavedRun interleave(tools::Headless &headless,
                                 const std::array<MapRenderer *, 2> &maps, const tools::View &view,
                                 int frames) {
    using Clock = std::chrono::steady_clock;
    InterleavedRun run;
    for (int i = -1; i < frames; ++i)
        for (std::size_t k = 0; k < 2; ++k) {
            maps[k]->setCamera(view.camera.orbit(360.0 * std::max(i, 0) / frames));
            headless.context.bindTarget();
            if (i < 0) {
                testing::inspect(*maps[k]).renderComplete(view.width, view.height);
                continue;
            }
            const auto t0 = Clock::now();
            run.stats[k].push_back(maps[k]->render(view.width, view.height));
            glFinish();
            run.ms[k].push_back(
                std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        }
    return run;
}

template <typename T> T medianOf(std::vector<T> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? T{} : v[v.size() / 2];
}

} // namespace loamap::bench
