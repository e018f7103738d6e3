// SPDX-License-Identifier: MIT
// loamap-view: the interactive kiosk viewer (issue 15). A window through SDL2 with GLES 3 on
// EGL, or --headless with a script, for CI and bug reports: the same Viewer either way.
#include "common/Main.h"

#include "Script.h"
#include "ScriptRunner.h"
#include "Viewer.h"
#include "common/Args.h"
#include "common/Headless.h"
#include "common/Png.h"
#include "common/ViewArgs.h"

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
    "usage: loamap-view PACK.loapack [--headless --script FILE [--dump DIR] [--stats FILE]]\n"
    "         [--kiosk] [--fullscreen] [--hud] [--idle-tour S] [--home-after S]\n"
    "         [--tour-leg S] [--tour-dwell S] [view options of loamap-render: --width W\n"
    "         --height H --look-at X,Y --distance M --pitch DEG --heading DEG --view MODE\n"
    "         --terrain smooth|stepped ...]\n"
    "  mouse: drag pans, wheel zooms about the cursor, right-drag rotates and tilts, a click\n"
    "  picks; touch: one finger pans, pinch zooms, two fingers turn, two fingers up/down tilt.\n"
    "  keys: 1 2 3 perspective/bird's-eye/pedestrian, L landmarks, T smooth/stepped terrain,\n"
    "  + - isocontour levels, V alpha/vertical transitions, H home, F full screen, Esc quit.\n"
    "  --kiosk      full screen, no cursor; --idle-tour S: a landmark tour after S s without\n"
    "               input (any input stops it); --home-after S: back home after S s idle\n"
    "  --headless   no display: an EGL pbuffer/surfaceless context; --script runs one command\n"
    "               a line (size, drag, wheel, pinch, rotate, tilt, key, click, wait, shot) on a\n"
    "               simulated 60 Hz clock; every `shot NAME` writes DIR/NAME.png, NAME-ids.png\n"
    "               and NAME.json; --stats FILE: frame count, frame-time median and p95\n";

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

// SDL key names to the viewer's.
std::string keyName(const SDL_Keysym &k) {
    if (k.sym == SDLK_ESCAPE) return "esc";
    if (k.sym == SDLK_PLUS || k.sym == SDLK_KP_PLUS || k.sym == SDLK_EQUALS) return "+";
    if (k.sym == SDLK_MINUS || k.sym == SDLK_KP_MINUS) return "-";
    return SDL_GetKeyName(k.sym);
}

Result<int> runWindow(view::Viewer &v, platform::SdlWindow &window) {
    v.onFullscreen = [&] { window.setFullscreen(!window.fullscreen()); };
    int fingers = 0;
    double lastGestureY = -1.0; // the two-finger centre's last height (0..1; < 0: none)
    Uint64 last = SDL_GetPerformanceCounter();
    auto resize = [&] {
        int w = 0, h = 0;
        window.drawableSize(w, h);
        v.resize(w, h, window.pixelRatio());
    };
    resize();
    const double ratio = window.pixelRatio(); // window points to framebuffer pixels
    while (!v.quitRequested()) {
        const Uint64 now = SDL_GetPerformanceCounter();
        const double dt = double(now - last) / double(SDL_GetPerformanceFrequency());
        last = now;
        if (v.advance(dt)) {
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            v.render();
            window.swap();
        }
        SDL_Event e;
        // Render on demand: an idle map sleeps in the event wait (10 Hz for the kiosk timers).
        bool got = v.advance(0.0) ? SDL_PollEvent(&e) : SDL_WaitEventTimeout(&e, 100);
        for (; got; got = SDL_PollEvent(&e)) {
            switch (e.type) {
            case SDL_QUIT:
                return 0;
            case SDL_WINDOWEVENT:
                if (e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED) resize();
                break;
            case SDL_FINGERDOWN:
                ++fingers;
                break;
            case SDL_FINGERUP:
                fingers = std::max(0, fingers - 1);
                lastGestureY = -1.0;
                break;
            case SDL_MULTIGESTURE:
                if (e.mgesture.numFingers == 2) {
                    const glm::dvec2 c(e.mgesture.x * v.width(), e.mgesture.y * v.height());
                    v.pointerUp(c); // the first finger's pan ends: two fingers now
                    if (std::abs(e.mgesture.dDist) > 1e-4) v.pinch(c, 1.0 + 3.0 * e.mgesture.dDist);
                    if (std::abs(e.mgesture.dTheta) > 1e-4)
                        v.twist(-e.mgesture.dTheta * 180.0 / 3.14159265358979);
                    // Both fingers moving up or down together (no pinch, no turn): tilt, 90° per
                    // screen height.
                    if (lastGestureY >= 0.0 && std::abs(e.mgesture.dDist) < 2e-3 &&
                        std::abs(e.mgesture.dTheta) < 2e-3)
                        v.tilt((lastGestureY - e.mgesture.y) * 90.0);
                    lastGestureY = e.mgesture.y;
                }
                break;
            case SDL_MOUSEBUTTONDOWN:
                if (fingers < 2)
                    v.pointerDown({e.button.x * ratio, e.button.y * ratio},
                                  e.button.button == SDL_BUTTON_RIGHT);
                break;
            case SDL_MOUSEMOTION:
                if (fingers < 2) v.pointerMove({e.motion.x * ratio, e.motion.y * ratio});
                break;
            case SDL_MOUSEBUTTONUP:
                v.pointerUp({e.button.x * ratio, e.button.y * ratio});
                break;
            case SDL_MOUSEWHEEL: {
                int x = 0, y = 0;
                SDL_GetMouseState(&x, &y);
                v.wheel({x * ratio, y * ratio}, e.wheel.preciseY);
                break;
            }
            case SDL_KEYDOWN:
                v.key(keyName(e.key.keysym));
                break;
            default:
                break;
            }
        }
    }
    return 0;
}

Result<int> run(int argc, char **argv) {
    auto args = tools::Args::parse(
        argc, argv,
        tools::withViewOptions(
            {"script", "dump", "stats", "idle-tour", "home-after", "tour-leg", "tour-dwell"}),
        tools::withViewFlags({"headless", "kiosk", "fullscreen", "hud", "help"}));
    if (!args) return tl::unexpected(args.error());
    if (args->has("help") || args->positionals().size() != 1) {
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
    auto reader = pack::PackReader::open(packPath);
    if (!reader) return failShown(reader.error());
    auto packPtr = std::make_shared<const pack::PackReader>(std::move(*reader));
    auto view = tools::parseView(*args, &packPtr->manifest()); // framing from the pack
    if (!view) return failShown(view.error());
    auto map = MapRenderer::create(packPtr, view->options);
    if (!map) return failShown(map.error());
    (*map)->setTileErrorCallback([&](std::uint32_t tile, const Error &e) {
        std::fprintf(stderr, "loamap-view: warning: tile %u skipped: %s\n", tile,
                     e.describe().c_str());
    });
    view::Viewer viewer(std::move(*map), OrbitView::of(view->camera), vo);
    if (headless) {
        viewer.resize(view->width, view->height, 1.0);
        return runHeadless(viewer, *ctx, *args);
    }
    return runWindow(viewer, *window);
}

} // namespace

int main(int argc, char **argv) { return tools::runTool("loamap-view", run, argc, argv); }
