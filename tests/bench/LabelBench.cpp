// SPDX-License-Identifier: MIT
// loamap-bench --label-placement N: the label placer's CPU time per frame with N road-label
// candidates on screen (the target: <= 2 ms for 500 on this machine). The bundled
// cities give at most ~100 candidates in a frame, so the candidates are synthetic: N street
// centrelines (random gentle polylines, 6-20 glyphs of text) spread over 3 x 2 km, seen at
// 1920 x 1080 from 2.2 km while the camera pans, with fades on a 60 Hz clock.
#include "LabelBench.h"

#include "labels/LabelPlacer.h"

#include <loamap/Camera.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

namespace loamap::bench {

int runLabelPlacementBench(int count) {
    pack::Manifest m;
    m.glyphs.width = 64, m.glyphs.height = 64, m.glyphs.emPx = 32, m.glyphs.spreadPx = 6;
    m.glyphs.glyphs = {{0, 0, 16, 20, 0, 20}};
    m.glyphs.pixels.assign(64 * 64, 255);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> x(-1500.0, 1500.0), y(-1000.0, 1000.0),
        turn(-0.25, 0.25), heading(0.0, 6.283);
    std::uniform_int_distribution<int> glyphs(6, 20);
    for (int i = 0; i < count; ++i) {
        pack::Label l;
        l.kind = pack::LabelKind::Road;
        l.rank = std::uint8_t(i % 4);
        const int n = glyphs(rng);
        l.text.assign(std::size_t(n), 'x');
        for (int g = 0; g < n; ++g)
            l.glyphs.push_back({0, float(18 * g), 0.0f});
        l.advancePx = float(18 * n);
        glm::dvec2 p(x(rng), y(rng));
        double h = heading(rng);
        for (int k = 0; k < 10; ++k) { // 9 segments of 40 m: a 360 m street
            l.pointsM.push_back({float(p.x), float(p.y), 0.0f});
            h += turn(rng);
            p += 40.0 * glm::dvec2(std::cos(h), std::sin(h));
        }
        m.labels.push_back(std::move(l));
    }
    LabelPlacer placer(m);
    const LabelOptions options;
    constexpr int W = 1920, H = 1080, kFrames = 240;
    std::vector<double> ms;
    std::size_t candidates = 0, shown = 0;
    for (int f = 0; f < kFrames; ++f) {
        const Camera cam =
            Camera::lookAt(glm::dvec3(-200.0 + 2.0 * f, 0.0, 0.0), 2200.0, 70.0, 0.0);
        const glm::dmat4 vp = cam.viewProjection(double(W) / H); // as LabelLayer does
        const ProjectFn project = [&](const glm::dvec3 &p, glm::dvec2 &px) {
            const glm::dvec3 w = Camera::projectWith(vp, p, W, H);
            if (!(w.z >= -1.0 && w.z <= 1.0)) return false;
            px = glm::dvec2(w);
            return true;
        };
        const auto t0 = std::chrono::steady_clock::now();
        const LabelFrame frame = placer.place(project, W, H, options, f / 60.0, {});
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
        candidates = std::max(candidates, frame.candidates);
        shown = std::max(shown, frame.labels.size());
    }
    std::sort(ms.begin(), ms.end());
    std::printf("{\"label_candidates_in_pack\": %d, \"label_candidates_on_screen_max\": %zu, "
                "\"labels_drawn_max\": %zu, \"frames\": %d, \"placement_ms_median\": %.3f, "
                "\"placement_ms_p95\": %.3f}\n",
                count, candidates, shown, kFrames, ms[ms.size() / 2], ms[ms.size() * 95 / 100]);
    return 0;
}

} // namespace loamap::bench
