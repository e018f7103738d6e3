// SPDX-License-Identifier: MIT
// loamap-soak PACK [--frames N] [--gpu-mib M] [--cpu-mib M] [--seed S] [--width W --height H]
// [--frame-ms MS] [--context-loss-every N] [--trim-every N], or --http URL for PACK:
// a long random camera walk over a pack with small memory budgets; view, terrain and
// transition modes switch every few hundred frames. Prints one JSON object (peak and final
// RSS, tiles evicted and re-decoded, the largest budget use) and exits non-zero when a budget
// was exceeded, a GL error was raised, or RSS grew after the first 500 frames (or a third of
// the run, when shorter) by more than 10 % plus the two budgets (memory the budgets bound is
// not a leak). A check, not a timing: no clock is asserted.
// --context-loss-every N: every N frames the walk stops, the map settles, the GL context is
// replaced by a new one (MapRenderer::contextLost, contextRestored) and the settled frame after
// it must be byte-identical to the one before. --trim-every N: every N frames the caches are
// trimmed (to a half, a quarter, nothing, in turn); the frames after refill. --http URL (or a URL
// as PACK): the pack streamed over HTTP range requests (tools/common/HttpSource.h).
#include "common/Headless.h"
#include "common/HttpSource.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
// Under AddressSanitizer freed memory waits in a quarantine of hundreds of MiB, under
// ThreadSanitizer the shadow grows with every address touched: RSS grows without a leak.
// LeakSanitizer checks the leaks there instead; the RSS growth is still printed.
constexpr bool kRssMeasuresLeaks = false;
#else
constexpr bool kRssMeasuresLeaks = true;
#endif

#include <loamap/Args.h>
#include <loamap/MapRenderer.h>

#include <GLES3/gl3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <thread>
#include <unistd.h>

using namespace loamap;

namespace {

double rssMiB() {
    std::ifstream in("/proc/self/statm");
    long pages = 0, resident = 0;
    in >> pages >> resident;
    return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

Result<int> run(int argc, char **argv) {
    auto args = tools::Args::parse(argc, argv,
                                   {"frames", "gpu-mib", "cpu-mib", "seed", "width", "height",
                                    "frame-ms", "context-loss-every", "trim-every", "http"},
                                   {});
    if (!args) return tl::unexpected(args.error());
    if (args->positionals().size() != (args->has("http") ? 0u : 1u))
        return fail(ErrorCode::InvalidArgument, "usage: loamap-soak (PACK | --http URL) [options]");
    const std::string input = args->get("http").value_or(
        args->positionals().empty() ? std::string() : args->positionals()[0]);
    const auto frames = args->integer("frames", 10000), gpuMiB = args->integer("gpu-mib", 16),
               cpuMiB = args->integer("cpu-mib", 8), seed = args->integer("seed", 1),
               width = args->integer("width", 320), height = args->integer("height", 240),
               frameMs = args->integer("frame-ms", 16),
               lossEvery = args->integer("context-loss-every", 0),
               trimEvery = args->integer("trim-every", 0);
    for (const auto *r :
         {&frames, &gpuMiB, &cpuMiB, &seed, &width, &height, &frameMs, &lossEvery, &trimEvery})
        if (!*r) return tl::unexpected(r->error());
    if (*frames < 10 || *gpuMiB < 1 || *cpuMiB < 1 || *width < 16 || *height < 16)
        return fail(ErrorCode::InvalidArgument, "--frames >= 10, budgets >= 1 MiB, size >= 16");
    if (*lossEvery < 0 || *trimEvery < 0)
        return fail(ErrorCode::InvalidArgument,
                    "--context-loss-every, --trim-every: 0 (never) or more");
    auto reader = tools::openPack(input); // a file, or a URL streamed over HTTP
    if (!reader) return tl::unexpected(reader.error());
    std::shared_ptr<const pack::PackReader> pack = std::move(*reader);
    auto made = tools::Headless::forProcess(*width, *height);
    if (!made) return tl::unexpected(made.error());
    tools::Headless *headless = *made;
    MapOptions o;
    o.streaming.gpuBudgetBytes = std::size_t(*gpuMiB) << 20;
    o.streaming.cpuBudgetBytes = std::size_t(*cpuMiB) << 20;
    o.streaming.decodeThreads = 2;
    o.view.transitionSeconds = 0.2;
    auto map = MapRenderer::create(pack, o);
    if (!map) return tl::unexpected(map.error());
    std::size_t bad = 0;
    (*map)->setTileErrorCallback([&](std::uint32_t, const Error &) { ++bad; });

    const auto &b = pack->manifest().origin.boundsM;
    std::mt19937 rng{std::uint32_t(*seed)};
    std::uniform_real_distribution<double> u(0.0, 1.0);
    glm::dvec2 target(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]));
    double distance = 800.0, pitch = 50.0, heading = 0.0;
    // RSS is compared from the 500th frame after the first complete one (or a third of what is
    // left): before that the workers are still decoding the first tiles.
    int firstComplete = -1, warm = -1;
    double rssWarm = 0.0, rssPeak = 0.0;
    std::size_t maxGpu = 0, maxCpu = 0, overBudget = 0, glErrors = 0;
    FrameStats last;
    int losses = 0, lossesIdentical = 0, trims = 0;
    double clockS = 0.0; // app time: 30 frames a second, settling frames included
    // Frames with the camera still until one is settled; its pixels (empty if none in 2000).
    auto settle = [&](const Camera &cam) {
        for (int i = 0; i < 2000; ++i) {
            (*map)->update(cam, clockS += 1.0 / 30.0);
            headless->context.bindTarget();
            if ((*map)->render(*width, *height).settled) return headless->context.readRgba();
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        return std::vector<std::uint8_t>();
    };
    // Frames are paced to at least --frame-ms (a 60 Hz display by default), so the decode
    // workers see the frame rate an app gives them; without it an empty frame takes 0.2 ms and
    // the walk runs ahead of every decode.
    auto due = std::chrono::steady_clock::now();
    for (int f = 0; f < *frames; ++f) {
        due += std::chrono::milliseconds(*frameMs);
        std::this_thread::sleep_until(due);
        // A random walk: the target drifts, the camera zooms between 100 m and 4 km.
        target += glm::dvec2(u(rng) - 0.5, u(rng) - 0.5) * distance * 0.05;
        target = glm::clamp(target, glm::dvec2(b[0], b[1]), glm::dvec2(b[2], b[3]));
        distance = std::clamp(distance * std::exp((u(rng) - 0.5) * 0.1), 100.0, 4000.0);
        pitch = std::clamp(pitch + (u(rng) - 0.5) * 4.0, 15.0, 90.0);
        heading = std::fmod(heading + (u(rng) - 0.5) * 6.0 + 360.0, 360.0);
        if (f % 300 == 299) {
            MapOptions next = (*map)->options();
            next.view.mode = ViewMode((f / 300) % 3);
            next.terrain.mode = (f / 300) % 2 ? TerrainMode::Stepped : TerrainMode::Smooth;
            next.loa.transition = (f / 600) % 2 ? TransitionMode::Vertical : TransitionMode::Alpha;
            if (auto s = (*map)->setOptions(next); !s) return tl::unexpected(s.error());
        }
        const Camera cam = Camera::lookAt(glm::dvec3(target, 0.0), distance, pitch, heading);
        if (*lossEvery > 0 && f % *lossEvery == *lossEvery - 1) {
            const std::vector<std::uint8_t> before = settle(cam);
            (*map)->contextLost();
            if (auto ok = headless->replaceContext(); !ok) return tl::unexpected(ok.error());
            if (auto ok = (*map)->contextRestored(); !ok) return tl::unexpected(ok.error());
            ++losses;
            const std::vector<std::uint8_t> after = settle(cam);
            lossesIdentical += !before.empty() && before == after;
        }
        if (*trimEvery > 0 && f % *trimEvery == *trimEvery - 1) {
            (*map)->trimMemory(std::array{0.5, 0.25, 0.0}[std::size_t(trims % 3)]);
            ++trims;
        }
        (*map)->update(cam, clockS += 1.0 / 30.0);
        headless->context.bindTarget();
        last = (*map)->render(*width, *height);
        for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError())
            ++glErrors;
        if (std::getenv("LOAMAP_SOAK_TRACE") && f % 250 == 0)
            std::fprintf(stderr, "frame %d: needed %u resident %u gpu %zu rss %.1f decoded %llu\n",
                         f, last.tilesNeeded, last.tilesResident, last.gpuBytes, rssMiB(),
                         (unsigned long long)last.tilesDecoded);
        maxGpu = std::max(maxGpu, last.gpuBytes), maxCpu = std::max(maxCpu, last.cpuBytes);
        if (last.gpuBytes > o.streaming.gpuBudgetBytes ||
            last.cpuBytes > o.streaming.cpuBudgetBytes)
            ++overBudget;
        const double rss = rssMiB();
        rssPeak = std::max(rssPeak, rss);
        if (firstComplete < 0 && last.complete) {
            firstComplete = f;
            warm = f + std::min(500, (*frames - f) / 3);
        }
        if (f == warm) rssWarm = rss;
    }
    const double rssEnd = rssMiB();
    // Growth beyond what the budgets allow is a leak. Tiles that the walk first needs after the
    // warm-up frame (more of them when the machine is loaded and decodes lag) may add up to the
    // GPU budget (llvmpipe's GPU memory is host memory) plus the CPU budget: not a leak. A
    // leak of 50 KB a frame still exceeds that within this run.
    const double allowed = rssWarm * 1.10 + double(*gpuMiB + *cpuMiB);
    const bool rssOk = warm >= 0 && (rssEnd <= allowed || !kRssMeasuresLeaks);
    std::printf(
        "{\"frames\": %d, \"gpu_budget_mib\": %d, \"cpu_budget_mib\": %d, \"max_gpu_mib\": %.2f, "
        "\"max_cpu_mib\": %.2f, \"frames_over_budget\": %zu, \"gl_errors\": %zu, \"bad_tiles\": "
        "%zu,\n"
        " \"first_complete_frame\": %d, \"tiles_evicted\": %llu, \"tiles_decoded\": %llu, "
        "\"rss_after_warmup_mib\": %.1f, "
        "\"rss_peak_mib\": %.1f, \"rss_end_mib\": %.1f, \"rss_growth\": %.3f,\n"
        " \"context_losses\": %d, \"restored_identical\": %d, \"trims\": %d}\n",
        *frames, *gpuMiB, *cpuMiB, double(maxGpu) / (1 << 20), double(maxCpu) / (1 << 20),
        overBudget, glErrors, bad, firstComplete, (unsigned long long)last.tilesEvicted,
        (unsigned long long)last.tilesDecoded, rssWarm, rssPeak, rssEnd,
        rssWarm > 0 ? rssEnd / rssWarm - 1.0 : 0.0, losses, lossesIdentical, trims);
    const bool restoresOk = lossesIdentical == losses;
    if (overBudget || glErrors || bad || !rssOk || !restoresOk) {
        std::fprintf(
            stderr, "loamap-soak: FAILED (%s%s%s%s%s)\n", overBudget ? "budget exceeded " : "",
            glErrors ? "GL errors " : "", bad ? "bad tiles " : "",
            restoresOk ? "" : "a restored frame differs ",
            rssOk ? "" : (warm < 0 ? "no complete frame" : "RSS grew beyond 10 % + the budgets"));
        return 1;
    }
    return 0;
}

} // namespace

int main(int argc, char **argv) { return tools::runTool("loamap-soak", run, argc, argv); }
