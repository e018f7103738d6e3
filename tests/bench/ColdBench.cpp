// SPDX-License-Identifier: MIT
#include "ColdBench.h"

#include "common/Headless.h"

#include <loamap/MapRenderer.h>

#include <GLES3/gl3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

namespace loamap::bench {

Result<int> runColdBench(const std::string &path, const tools::View &view, int runs) {
    using Clock = std::chrono::steady_clock;
    auto ms = [](Clock::duration d) {
        return std::chrono::duration<double, std::milli>(d).count();
    };
    auto made = tools::Headless::forProcess(view.width, view.height);
    if (!made) return tl::unexpected(made.error());
    tools::Headless *headless = *made;
    std::vector<double> total, open, create, frames;
    std::uint32_t drawn = 0;
    for (int run = 0; run < runs; ++run) {
        const auto t0 = Clock::now();
        auto reader = pack::PackReader::open(path);
        if (!reader) return tl::unexpected(reader.error());
        auto pack = std::make_shared<const pack::PackReader>(std::move(*reader));
        const auto t1 = Clock::now();
        auto map = MapRenderer::create(pack, view.options);
        if (!map) return tl::unexpected(map.error());
        (*map)->setCamera(view.camera);
        const auto t2 = Clock::now();
        headless->context.bindTarget();
        int n = 0;
        for (; n < 100000; ++n) {
            const FrameStats st = (*map)->render(view.width, view.height);
            if (st.complete) {
                drawn = st.tilesResident + st.terrainTiles;
                break;
            }
            std::this_thread::sleep_for(std::chrono::microseconds(200)); // the decoders work
        }
        glFinish();
        const auto t3 = Clock::now();
        open.push_back(ms(t1 - t0)), create.push_back(ms(t2 - t1)), total.push_back(ms(t3 - t0));
        frames.push_back(double(n + 1));
    }
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    };
    std::printf("{\"pack\": \"%s\", \"width\": %d, \"height\": %d, \"runs\": %d, "
                "\"renderer\": \"%s\",\n \"first_picture_ms_first\": %.1f, "
                "\"first_picture_ms_median\": %.1f,\n \"open_ms_median\": %.1f, "
                "\"create_ms_median\": %.1f, \"frames_to_complete_median\": %.0f, "
                "\"tiles_drawn\": %u}\n",
                path.c_str(), view.width, view.height, runs,
                headless->context.rendererString().c_str(), total.front(), median(total),
                median(open), median(create), median(frames), drawn);
    return 0;
}

} // namespace loamap::bench
