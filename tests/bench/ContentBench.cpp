// SPDX-License-Identifier: MIT
#include "ContentBench.h"

#include "common/Headless.h"

#include <loamap/MapRenderer.h>
#include <loamap/testing/RendererInspector.h>

#include <GLES3/gl3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace loamap::bench {

Result<int> runContentBench(std::shared_ptr<const pack::PackReader> pack, const tools::View &view,
                            int frames, int markers) {
    using Clock = std::chrono::steady_clock;
    auto made = tools::Headless::forProcess(view.width, view.height);
    if (!made) return tl::unexpected(made.error());
    tools::Headless *headless = *made;
    const pack::Manifest &m = pack->manifest();
    std::unique_ptr<MapRenderer> maps[2];
    for (int k = 0; k < 2; ++k) {
        MapOptions o = view.options;
        o.labels.enabled = true;
        o.labels.pois = o.labels.attribution = k == 0;
        auto map = MapRenderer::create(pack, o);
        if (!map) return tl::unexpected(map.error());
        maps[k] = std::move(*map);
    }
    // Markers at POIs spread through the pack, 24 x 32 px pins with a text.
    std::vector<std::uint8_t> pin(24 * 32 * 4, 0);
    for (std::size_t i = 0; i < pin.size(); i += 4)
        pin[i] = 220, pin[i + 1] = 30, pin[i + 2] = 30, pin[i + 3] = 255;
    for (int i = 0; i < markers && !m.pois.empty(); ++i) {
        const auto &p = m.labels[m.pois[std::size_t(i) * m.pois.size() / markers].label].pointsM[0];
        Marker mk;
        mk.id = std::uint32_t(i), mk.positionM = {p[0], p[1]}, mk.rgba = pin;
        mk.width = 24, mk.height = 32, mk.text = "Stop " + std::to_string(i), mk.priority = i;
        if (auto ok = maps[0]->setMarker(mk); !ok) return tl::unexpected(ok.error());
    }
    std::vector<double> times[2], placement;
    std::vector<std::uint32_t> drawn;
    for (int i = -1; i < frames; ++i)
        for (int k = 0; k < 2; ++k) {
            maps[k]->setCamera(view.camera.orbit(360.0 * std::max(i, 0) / frames));
            headless->context.bindTarget();
            if (i < 0) {
                testing::inspect(*maps[k]).renderComplete(view.width, view.height);
                continue;
            }
            const auto t0 = Clock::now();
            const FrameStats st = maps[k]->render(view.width, view.height);
            glFinish();
            times[k].push_back(
                std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
            if (k == 0) placement.push_back(st.labelPlacementMs), drawn.push_back(st.labelsDrawn);
        }
    auto median = [](auto v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    };
    const double with = median(times[0]), without = median(times[1]);
    std::printf("{\"pack\": \"%s\", \"width\": %d, \"height\": %d, \"frames\": %d, "
                "\"renderer\": \"%s\",\n \"pois_in_pack\": %zu, \"markers\": %d, "
                "\"labels_drawn_with_content\": %u,\n \"frame_ms_median_content\": %.3f, "
                "\"frame_ms_median_labels_only\": %.3f, \"content_frame_ratio\": %.3f,\n"
                " \"label_placement_ms_median_content\": %.3f}\n",
                pack->path().c_str(), view.width, view.height, frames,
                headless->context.rendererString().c_str(), m.pois.size(), markers, median(drawn),
                with, without, with / without, median(placement));
    return 0;
}

} // namespace loamap::bench
