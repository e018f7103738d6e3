// SPDX-License-Identifier: MIT
// loamap-view: the interactive kiosk viewer. A window through SDL2 with GLES 3 on
// EGL, or --headless with a script, for CI and bug reports: the same Viewer either way.
#include "Script.h"
#include "ScriptRunner.h"
#include "Viewer.h"
#include "Window.h"
#include "common/Headless.h"
#include "common/HttpSource.h"
#include "common/Png.h"
#include "common/RouteArgs.h"
#include "common/ViewArgs.h"

#include <loamap/Args.h>
#include <loamap/FileIo.h>
#include <loamap/platform/SdlWindow.h>

#include <GLES3/gl3.h>

#include <SDL.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

using namespace loamap;

namespace {

constexpr const char *kUsage =
    "usage: loamap-view PACK.loapack [PACK ...] [--headless --script FILE [--dump DIR] [--stats "
    "FILE]]\n"
    "         [--kiosk] [--fullscreen] [--hud] [--idle-tour S] [--home-after S]\n"
    "         [--tour-leg S] [--tour-dwell S] [--trace FILE.gpx [--trace-speed X]]\n"
    "         [--follow off|north-up|course-up] [route options of loamap-render: --route FILE\n"
    "         | --route-from LAT,LON --route-to LAT,LON [--walk], --location ...]\n"
    "         [view options of loamap-render: --width W\n"
    "         --height H --look-at X,Y --distance M --pitch DEG --heading DEG --view MODE\n"
    "         --terrain smooth|stepped --style FILE|day|night ...]\n"
    "  mouse: drag pans, wheel zooms about the cursor, right-drag rotates and tilts, a click\n"
    "  picks; touch: one finger pans, pinch zooms, two fingers turn, two fingers up/down tilt.\n"
    "  keys: 1 2 3 perspective/bird's-eye/pedestrian, L landmarks, T smooth/stepped terrain,\n"
    "  + - isocontour levels, V alpha/vertical transitions, H home, F full screen, Esc quit.\n"
    "  --kiosk      full screen, no cursor; --idle-tour S: a landmark tour after S s without\n"
    "               input (any input stops it); --home-after S: back home after S s idle\n"
    "  --headless   no display: an EGL pbuffer/surfaceless context; --script runs one command\n"
    "               a line (size, drag, wheel, pinch, rotate, tilt, key, click, wait, shot,\n"
    "               location, follow) on a\n"
    "               simulated 60 Hz clock; every `shot NAME` writes DIR/NAME.png, NAME-ids.png\n"
    "               and NAME.json; --stats FILE: frame count, frame-time median and p95\n"
    "  --trace      replays a GPX 1.1 track (trkpt with time) as the user's position, in real\n"
    "               time or --trace-speed X times faster; --follow: the follow camera\n";

Result<int> runHeadless(view::Viewer &v, platform::EglContext &ctx, const tools::Args &args) {
    const auto scriptPath = args.get("script");
    if (!scriptPath) return fail(ErrorCode::InvalidArgument, "--headless needs --script FILE");
    auto script = view::loadScript(*scriptPath);
    if (!script) return tl::unexpected(script.error());
    std::vector<view::WaitStat> waits;
    if (auto ok =
            view::runScript(v, ctx, *script, *scriptPath, args.get("dump").value_or(""), &waits);
        !ok)
        return tl::unexpected(ok.error());
    const view::FrameTimes t = view::frameTimes(v);
    std::ostringstream json;
    json << "{\"frames\": " << v.framesRendered() << ", \"frame_ms_median\": " << t.medianMs
         << ", \"frame_ms_p95\": " << t.p95Ms << ", \"waits\": [";
    for (std::size_t i = 0; i < waits.size(); ++i)
        json << (i ? ", " : "") << "{\"line\": " << waits[i].line << ", \"ms\": " << waits[i].ms
             << ", \"frames\": " << waits[i].frames << "}";
    json << "]}\n";
    const std::string buf = json.str();
    std::printf("loamap-view: %s", buf.c_str());
    if (const auto stats = args.get("stats"))
        if (auto ok = view::writeText(*stats, buf); !ok) return tl::unexpected(ok.error());
    return 0;
}

Result<int> run(int argc, char **argv) {
    auto args = tools::Args::parse(argc, argv,
                                   tools::withRouteOptions(tools::withViewOptions(
                                       {"script", "dump", "stats", "idle-tour", "home-after",
                                        "tour-leg", "tour-dwell", "trace", "trace-speed"})),
                                   tools::withRouteFlags(tools::withViewFlags(
                                       {"headless", "kiosk", "fullscreen", "hud", "help"})));
    if (!args) return tl::unexpected(args.error());
    if (args->has("help") || args->positionals().empty()) {
        std::fputs(kUsage, args->has("help") ? stdout : stderr);
        return args->has("help") ? 0 : 2;
    }
    const bool headless = args->has("headless");
    const std::string packPath = args->positionals()[0];
    view::ViewerOptions vo;
    vo.hud = args->has("hud");
    for (auto [name, target] :
         {std::pair{"idle-tour", &vo.idleTourS}, std::pair{"home-after", &vo.homeAfterS},
          std::pair{"tour-leg", &vo.tour.legSeconds},
          std::pair{"tour-dwell", &vo.tour.dwellSeconds}}) {
        auto x = args->number(name, *target);
        if (!x) return tl::unexpected(x.error());
        if (!(*x >= 0.0))
            return fail(ErrorCode::InvalidArgument, std::string("--") + name + " must be >= 0");
        *target = *x;
    }
    // The window comes first, so a bad pack can be shown to whoever stands at the kiosk.
    std::unique_ptr<platform::SdlWindow> window;
    platform::EglContext *ctx = nullptr;
    auto viewArgs = tools::parseView(*args, nullptr);
    if (!viewArgs) return tl::unexpected(viewArgs.error());
    if (headless) {
        auto h = tools::Headless::forProcess(viewArgs->width, viewArgs->height);
        if (!h) return tl::unexpected(h.error());
        ctx = &(*h)->context;
    } else {
        platform::SdlWindowOptions wo;
        wo.title = "loamap - " + std::filesystem::path(packPath).filename().string();
        wo.width = viewArgs->width;
        wo.height = viewArgs->height;
        wo.fullscreen = args->has("kiosk") || args->has("fullscreen");
        wo.hideCursor = args->has("kiosk");
        auto w = platform::SdlWindow::create(wo);
        if (!w) return tl::unexpected(w.error());
        window = std::move(*w);
    }
    auto failShown = [&](const Error &e) -> Result<int> {
        if (window) platform::SdlWindow::showError("loamap-view", e.describe());
        return tl::unexpected(e);
    };
    auto reader = tools::openPack(packPath); // a file, or a URL streamed over HTTP
    if (!reader) return failShown(reader.error());
    std::shared_ptr<const pack::PackReader> packPtr = std::move(*reader);
    auto view = tools::parseView(*args, &packPtr->manifest()); // framing from the pack
    if (!view) return failShown(view.error());
    auto map = MapRenderer::create(packPtr, view->options);
    if (!map) return failShown(map.error());
    for (std::size_t i = 1; i < args->positionals().size(); ++i) { // neighbouring regions
        auto more = tools::openPack(args->positionals()[i]);
        if (!more) return failShown(more.error());
        if (auto added = (*map)->addPack(*more); !added) return failShown(added.error());
    }
    (*map)->setTileErrorCallback([&](std::uint32_t tile, const Error &e) {
        std::fprintf(stderr, "loamap-view: warning: tile %u skipped: %s\n", tile,
                     e.describe().c_str());
    });
    auto route = tools::routeFromArgs(*args, **map); // on every pack's roads, joined
    if (!route) return failShown(route.error());
    if (auto ok = tools::applyRouteAndLenses(*args, *route, **map); !ok)
        return failShown(ok.error());
    view::Viewer viewer(std::move(*map), OrbitView::of(view->camera), vo);
    if (const auto trace = args->get("trace")) { // a GPS trace replayed as the user's position
        auto fixes = view::loadGpx(*trace);
        if (!fixes) return failShown(fixes.error());
        auto speed = args->number("trace-speed", 1.0);
        if (!speed) return tl::unexpected(speed.error());
        if (!(*speed > 0.0 && *speed <= 1000.0))
            return fail(ErrorCode::InvalidArgument, "--trace-speed must be in (0, 1000]");
        viewer.setTrace(std::move(*fixes), *speed);
    }
    if (const auto follow = args->get("follow")) {
        if (*follow != "off" && *follow != "north-up" && *follow != "course-up")
            return fail(ErrorCode::InvalidArgument, "--follow is off, north-up or course-up");
        viewer.setFollow(view::followModeOf(*follow));
    }
    if (headless) {
        viewer.resize(view->width, view->height, 1.0);
        return runHeadless(viewer, *ctx, *args);
    }
    if (const auto path = args->get("script")) { // a scripted window (SDL offscreen in CI)
        auto script = view::loadScript(*path);
        if (!script) return failShown(script.error());
        return view::runWindow(viewer, *window, &*script, *path, args->get("dump").value_or(""));
    }
    return view::runWindow(viewer, *window);
}

} // namespace

int main(int argc, char **argv) { return tools::runTool("loamap-view", run, argc, argv); }
