// SPDX-License-Identifier: MIT
#include "IsoTableBench.h"

#include "common/Headless.h"
#include "pipeline/pipeline.h"

#include <loamap/MapRenderer.h>
#include <loamap/testing/RendererInspector.h>

#include <GLES3/gl3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

namespace loamap::bench {

int runIsoTableBench(int frames) {
    using Clock = std::chrono::steady_clock;
    constexpr int W = 1024, H = 768;
    auto made = tools::Headless::forProcess(W, H);
    if (!made) {
        std::fprintf(stderr, "loamap-bench: %s\n", made.error().describe().c_str());
        return 1;
    }
    tools::Headless *headless = *made;
    // A square box of about 22 km in the tile (lon 1.70..1.967, lat 41.50..41.70).
    const std::array<double, 4> box{1.70, 41.50, 1.967, 41.70};
    const double extentM = 0.2 * 111320.0;
    std::printf("| samples | 5 steps | 10 steps | 15 steps | 20 steps |\n|---|---|---|---|---|\n");
    std::string json;
    for (const int n : {64, 128, 256}) {
        prep::Settings s;
        s.demPath = std::string(LOAMAP_TEST_DATA_DIR) + "/dem/N41E001.hgt";
        s.bboxDeg = box;
        s.terrainSpacingM = extentM / double(n - 1);
        const auto path = std::filesystem::temp_directory_path() /
                          ("loamap-iso-" + std::to_string(n) + ".loapack");
        auto built = prep::buildPack("", path.string(), s, {});
        if (!built) {
            std::fprintf(stderr, "loamap-bench: %s\n", built.error().describe().c_str());
            return 1;
        }
        auto reader = pack::PackReader::open(path.string());
        if (!reader) return 1;
        auto pack = std::make_shared<const pack::PackReader>(std::move(*reader));
        std::filesystem::remove(path);
        const auto &b = pack->manifest().origin.boundsM;
        const glm::dvec3 centre(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]),
                                pack->manifest().terrain.minM);
        std::printf("| %d² |", n);
        for (const int levels : {5, 10, 15, 20}) {
            MapOptions o;
            o.terrain.mode = TerrainMode::Stepped;
            o.terrain.levels = levels;
            o.terrain.pixelError = 0.25; // the whole grid, as the thesis draws it
            o.labels.enabled = false;
            auto map = MapRenderer::create(pack, o);
            if (!map) return 1;
            const Camera base = Camera::lookAt(centre, 1.4 * extentM, 40.0, 0.0);
            std::vector<double> ms;
            std::uint64_t triangles = 0;
            for (int i = -1; i < frames; ++i) {
                (*map)->setCamera(base.orbit(360.0 * std::max(i, 0) / frames));
                headless->context.bindTarget();
                if (i < 0) { // tiles loaded and tessellated before the clock runs
                    testing::inspect(**map).renderComplete(W, H);
                    continue;
                }
                const auto t0 = Clock::now();
                const FrameStats st = (*map)->render(W, H);
                glFinish();
                ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
                triangles = std::max(triangles, st.terrainTriangles);
            }
            std::sort(ms.begin(), ms.end());
            const double median = ms[ms.size() / 2];
            std::printf(" %.1f |", 1000.0 / median);
            char line[256];
            std::snprintf(
                line, sizeof line,
                "{\"samples\": %d, \"steps\": %d, \"fps\": %.2f, \"frame_ms_median\": %.2f, "
                "\"terrain_triangles\": %llu}\n",
                n, levels, 1000.0 / median, median, static_cast<unsigned long long>(triangles));
            json += line;
        }
        std::printf("\n");
    }
    std::printf("\nThesis Table 5.2 (GeForce 9800 GT): 256² samples, 20 steps: 1.87 fps.\n");
    std::printf("renderer: %s\n%s", headless->context.rendererString().c_str(), json.c_str());
    return 0;
}

} // namespace loamap::bench
