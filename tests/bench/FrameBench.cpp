// SPDX-License-Identifier: MIT
// loamap-bench PACK [--frames N] [view options]: headless frame benchmark; prints one JSON
// object. Reports, never asserts.
#include "FrameBench.h"

#include "AbBench.h"
#include "ColdBench.h"
#include "ContentBench.h"
#include "Interleaved.h"
#include "codec/TileCodec.h"
#include "common/Headless.h"
#include "common/HttpSource.h"
#include "common/RouteArgs.h"
#include "common/ViewArgs.h"

#include <loamap/Isocontours.h>
#include <loamap/MapRenderer.h>
#include <loamap/testing/RendererInspector.h>

#include <GLES3/gl3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sys/resource.h>

using loamap::testing::inspect;

namespace loamap::bench {

namespace {

using Clock = std::chrono::steady_clock;
double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

} // namespace

// With a route: the same orbit drawn by two renderers, one with the route, its corridor and
// destination lenses (and any lenses asked for), one without, frames interleaved so both
// see the same machine state; prints both medians and their ratio. With --location as well:
// the route with the user's position (the puck, the dimmed part travelled) against the same
// route without it.
Result<int> runRouteBench(const tools::Args &args, std::shared_ptr<const pack::PackReader> pack,
                          const tools::View &view, int frames, const Route &route) {
    auto made = tools::Headless::forProcess(view.width, view.height);
    if (!made) return tl::unexpected(made.error());
    tools::Headless *headless = *made;
    std::unique_ptr<MapRenderer> maps[2];
    for (int k = 0; k < 2; ++k) {
        auto m = MapRenderer::create(pack, view.options);
        if (!m) return tl::unexpected(m.error());
        maps[k] = std::move(*m);
        if (k == 0)
            if (auto ok = tools::applyRouteAndLenses(args, route, *maps[k]); !ok)
                return tl::unexpected(ok.error());
        if (k == 1 && args.has("location"))
            if (auto ok = maps[k]->setRoute(route.pointsM); !ok) return tl::unexpected(ok.error());
    }
    const char *what = args.has("location") ? "location" : "route";
    std::vector<double> times[2];
    FrameStats last[2];
    for (int i = -1; i < frames; ++i)
        for (int k = 0; k < 2; ++k) {
            maps[k]->setCamera(view.camera.orbit(360.0 * std::max(i, 0) / frames));
            headless->context.bindTarget();
            if (i < 0) { // warm: every tile either needs, uploaded
                inspect(*maps[k]).renderComplete(view.width, view.height);
                continue;
            }
            const auto f0 = Clock::now();
            last[k] = maps[k]->render(view.width, view.height);
            glFinish();
            times[k].push_back(ms(Clock::now() - f0));
        }
    double median[2];
    for (int k = 0; k < 2; ++k) {
        std::sort(times[k].begin(), times[k].end());
        median[k] = times[k][times[k].size() / 2];
    }
    std::printf("{\"pack\": \"%s\", \"width\": %d, \"height\": %d, \"frames\": %d, "
                "\"renderer\": \"%s\",\n \"route_length_m\": %.0f, \"route_points\": %zu, "
                "\"lenses\": %zu,\n \"frame_ms_median_%s\": %.3f, "
                "\"frame_ms_median_no_%s\": %.3f, \"%s_frame_ratio\": %.3f,\n"
                " \"triangles_%s\": %llu, \"triangles_no_%s\": %llu}\n",
                pack->path().c_str(), view.width, view.height, frames,
                headless->context.rendererString().c_str(), route.lengthM, route.pointsM.size(),
                maps[0]->lensCount(), what, median[0], what, median[1], what, median[0] / median[1],
                what, static_cast<unsigned long long>(last[0].triangles), what,
                static_cast<unsigned long long>(last[1].triangles));
    return 0;
}

// --labels on: the same orbit by two renderers, labels on and off, frames interleaved; prints
// both medians, their ratio and the label placement's CPU time per frame.
Result<int> runLabelBench(std::shared_ptr<const pack::PackReader> pack, const tools::View &view,
                          int frames) {
    auto made = tools::Headless::forProcess(view.width, view.height);
    if (!made) return tl::unexpected(made.error());
    tools::Headless *headless = *made;
    std::unique_ptr<MapRenderer> maps[2];
    for (int k = 0; k < 2; ++k) {
        MapOptions o = view.options;
        o.labels.enabled = k == 0;
        auto m = MapRenderer::create(pack, o);
        if (!m) return tl::unexpected(m.error());
        maps[k] = std::move(*m);
    }
    const InterleavedRun run = interleave(*headless, {maps[0].get(), maps[1].get()}, view, frames);
    std::vector<double> placement;
    std::vector<std::uint32_t> candidates, drawn;
    for (const FrameStats &st : run.stats[0])
        placement.push_back(st.labelPlacementMs), candidates.push_back(st.labelCandidates),
            drawn.push_back(st.labelsDrawn);
    const double on = medianOf(run.ms[0]), off = medianOf(run.ms[1]);
    std::printf("{\"pack\": \"%s\", \"width\": %d, \"height\": %d, \"frames\": %d, "
                "\"renderer\": \"%s\",\n \"labels_in_pack\": %zu, \"label_candidates\": %u, "
                "\"labels_drawn\": %u,\n \"frame_ms_median_labels\": %.3f, "
                "\"frame_ms_median_no_labels\": %.3f, \"label_frame_ratio\": %.3f,\n"
                " \"label_placement_ms_median\": %.3f}\n",
                pack->path().c_str(), view.width, view.height, frames,
                headless->context.rendererString().c_str(), pack->manifest().labels.size(),
                medianOf(candidates), medianOf(drawn), on, off, on / off, medianOf(placement));
    return 0;
}

Result<int> runFrameBench(const tools::Args &args) {
    if (args.positionals().size() != 1)
        return fail(ErrorCode::InvalidArgument, "expected one pack");
    if (args.has("cold")) {
        auto runs = args.integer("cold", 5);
        if (!runs || *runs < 1 || *runs > 1000)
            return fail(ErrorCode::InvalidArgument, "--cold must be 1..1000 runs");
        auto reader = pack::PackReader::open(args.positionals()[0]);
        if (!reader) return tl::unexpected(reader.error());
        auto view = tools::parseView(args, &reader->manifest());
        if (!view) return tl::unexpected(view.error());
        return runColdBench(args.positionals()[0], *view, *runs);
    }
    auto reader = tools::openPack(args.positionals()[0]); // a file, or a URL over HTTP
    if (!reader) return tl::unexpected(reader.error());
    std::shared_ptr<const pack::PackReader> pack = std::move(*reader);
    auto view = tools::parseView(args, &pack->manifest());
    if (!view) return tl::unexpected(view.error());
    auto frames = args.integer("frames", 120);
    if (!frames || *frames < 2) return fail(ErrorCode::InvalidArgument, "--frames must be >= 2");
    auto route = tools::routeFromArgs(args, *pack);
    if (!route) return tl::unexpected(route.error());
    if (*route) return runRouteBench(args, pack, *view, int(*frames), **route);
    if (args.get("labels") == std::optional<std::string>("on"))
        return runLabelBench(pack, *view, int(*frames));
    if (auto json = args.get("ab")) return runAbBench(pack, *view, int(*frames), *json);
    if (args.get("content") == std::optional<std::string>("on")) {
        auto markers = args.integer("markers", 24);
        if (!markers || *markers < 0 || *markers > 4096)
            return fail(ErrorCode::InvalidArgument, "--markers must be 0..4096");
        return runContentBench(pack, *view, int(*frames), *markers);
    }

    // Decode throughput, single thread, every tile (what a worker does per tile).
    const auto d0 = Clock::now();
    std::size_t decoded = 0, decodedTris = 0, blobBytes = 0;
    for (std::size_t t = 0; t < pack->manifest().tiles.size(); ++t) {
        auto blob = pack->tileBlob(t);
        if (!blob) continue;
        blobBytes += blob->size();
        if (auto mesh = decodeTile(*blob)) ++decoded, decodedTris += mesh->indices.size() / 3;
    }
    const double decodeMs = ms(Clock::now() - d0);
    const double decodeS = std::max(decodeMs, 1e-6) / 1000.0;
    const auto packBytes = std::filesystem::file_size(pack->path());

    // Step tessellation throughput over every terrain tile (output triangles per second).
    double tessTrisPerS = 0.0;
    if (pack->manifest().terrain.present) {
        const auto &tr = pack->manifest().terrain;
        const Isovalues iso = isovaluesForLevels(tr.minM, tr.maxM, view->options.terrain.levels);
        std::size_t outTris = 0;
        double ms = 0.0;
        for (std::size_t t = 0; t < pack->manifest().tiles.size(); ++t) {
            if (pack->manifest().tiles[t].loa != pack::kTerrainLoa) continue;
            auto blob = pack->tileBlob(t);
            auto mesh = blob ? decodeTile(*blob) : Result<TileMesh>(tl::unexpected(blob.error()));
            if (!mesh) continue;
            const auto s0 = Clock::now();
            const SteppedMesh m =
                tessellateSteps(mesh->positions, mesh->indices, iso, 2, mesh->normals);
            ms += std::chrono::duration<double, std::milli>(Clock::now() - s0).count();
            outTris += m.indices.size() / 3;
        }
        tessTrisPerS = ms > 0 ? 1000.0 * double(outTris) / ms : 0.0;
    }

    auto made = tools::Headless::forProcess(view->width, view->height);
    if (!made) return tl::unexpected(made.error());
    tools::Headless *headless = *made;
    const auto t0 = Clock::now();
    auto map = MapRenderer::create(pack, view->options);
    if (!map) return tl::unexpected(map.error());
    (*map)->setCamera(view->camera);
    headless->context.bindTarget();
    const FrameStats first = inspect(**map).renderComplete(view->width, view->height);
    glFinish();
    const double firstFrameMs = ms(Clock::now() - t0);

    // The fixed path: one orbit around the look-at point, tiles streaming as needed.
    std::vector<double> times;
    FrameStats last;
    for (int i = 0; i < *frames; ++i) {
        (*map)->setCamera(view->camera.orbit(360.0 * i / *frames));
        const auto f0 = Clock::now();
        headless->context.bindTarget();
        last = (*map)->render(view->width, view->height);
        glFinish(); // llvmpipe renders at the flush: time the whole frame
        times.push_back(ms(Clock::now() - f0));
    }
    std::vector<double> sorted = times;
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted[sorted.size() / 2];
    const double p95 =
        sorted[std::min(sorted.size() - 1, std::size_t(0.95 * double(sorted.size())))];
    struct rusage ru {};
    getrusage(RUSAGE_SELF, &ru);
    std::printf(
        "{\"pack\": \"%s\", \"width\": %d, \"height\": %d, \"frames\": %d, \"renderer\": \"%s\",\n"
        " \"frame_ms_median\": %.3f, \"frame_ms_p95\": %.3f, \"first_frame_ms\": %.3f,\n"
        " \"first_frame_complete\": %s, \"tiles_decoded_per_s\": %.1f, \"peak_rss_mb\": %.1f,\n"
        " \"draw_calls\": %u, \"triangles\": %llu, \"gpu_mb\": %.2f, \"landmarks\": %s, "
        "\"active_landmarks\": %u,\n"
        " \"terrain\": \"%s\", \"terrain_levels\": %d, \"terrain_triangles\": %llu, "
        "\"tessellation_tris_per_s\": %.0f,\n"
        " \"tessellation_ms_first_frame\": %.2f,\n"
        " \"pack_bytes\": %llu, \"decode_triangles_per_s\": %.0f, \"decode_mb_per_s\": %.2f}\n",
        pack->path().c_str(), view->width, view->height, *frames,
        headless->context.rendererString().c_str(), median, p95, firstFrameMs,
        first.complete ? "true" : "false", decodeMs > 0 ? 1000.0 * double(decoded) / decodeMs : 0.0,
        double(ru.ru_maxrss) / 1024.0, last.drawCalls,
        static_cast<unsigned long long>(last.triangles), double(last.gpuBytes) / (1 << 20),
        view->options.landmarks.enabled ? "true" : "false", last.activeLandmarks,
        view->options.terrain.mode == TerrainMode::Stepped ? "stepped" : "smooth",
        view->options.terrain.levels, static_cast<unsigned long long>(last.terrainTriangles),
        tessTrisPerS, first.tessellationMs, static_cast<unsigned long long>(packBytes),
        double(decodedTris) / decodeS, double(blobBytes) / (1 << 20) / decodeS);
    return 0;
}

} // namespace loamap::bench

namespace loamap::bench {
std::set<std::string> frameBenchOptions() {
    return tools::withRouteOptions(
        tools::withViewOptions({"frames", "content", "markers", "cold", "ab"}));
}
} // namespace loamap::bench
