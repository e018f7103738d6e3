// SPDX-License-Identifier: MIT
#include "ContentBench.h"

#include "Interleaved.h"

#include <loamap/MapRenderer.h>
#include <loamap/testing/RendererInspector.h>

#include <GLES3/gl3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace loamap::bench {

Result<int> runContentBench(std::shared_ptr<const pack::PackReader> pack, const tools::View &view,
                            int frames, int markers) {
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
    const InterleavedRun run = interleave(*headless, {maps[0].get(), maps[1].get()}, view, frames);
    std::vector<double> placement;
    std::vector<std::uint32_t> drawn;
    for (const FrameStats &st : run.stats[0])
        placement.push_back(st.labelPlacementMs), drawn.push_back(st.labelsDrawn);
    const double with = medianOf(run.ms[0]), without = medianOf(run.ms[1]);
    std::printf("{\"pack\": \"%s\", \"width\": %d, \"height\": %d, \"frames\": %d, "
                "\"renderer\": \"%s\",\n \"pois_in_pack\": %zu, \"markers\": %d, "
                "\"labels_drawn_with_content\": %u,\n \"frame_ms_median_content\": %.3f, "
                "\"frame_ms_median_labels_only\": %.3f, \"content_frame_ratio\": %.3f,\n"
                " \"label_placement_ms_median_content\": %.3f}\n",
                pack->path().c_str(), view.width, view.height, frames,
                headless->context.rendererString().c_str(), m.pois.size(), markers, medianOf(drawn),
                with, without, with / without, medianOf(placement));
    return 0;
}

} // namespace loamap::bench
