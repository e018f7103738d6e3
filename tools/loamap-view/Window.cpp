// SPDX-License-Identifier: MIT
#include "Window.h"

#include "ScriptRunner.h"
#include "common/Png.h"

#include <loamap/testing/GlFrame.h>
#include <loamap/testing/RendererInspector.h>

#include <SDL.h>
#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>

using loamap::testing::inspect;

namespace loamap::view {

namespace {

constexpr double kPi = 3.14159265358979323846;

// SDL key names to the viewer's.
std::string keyName(const SDL_Keysym &k) {
    if (k.sym == SDLK_ESCAPE) return "esc";
    if (k.sym == SDLK_PLUS || k.sym == SDLK_KP_PLUS || k.sym == SDLK_EQUALS) return "+";
    if (k.sym == SDLK_MINUS || k.sym == SDLK_KP_MINUS) return "-";
    return SDL_GetKeyName(k.sym);
}

// The window's input state: fingers down, the two-finger centre's last height.
struct Input {
    int fingers = 0;
    double lastGestureY = -1.0; // 0..1; < 0: none
};

// One SDL event into the viewer. `ratio`: framebuffer pixels per window point.
void handle(Viewer &v, const SDL_Event &e, Input &in, double ratio) {
    switch (e.type) {
    case SDL_FINGERDOWN:
        ++in.fingers;
        break;
    case SDL_FINGERUP:
        in.fingers = std::max(0, in.fingers - 1);
        in.lastGestureY = -1.0;
        break;
    case SDL_MULTIGESTURE:
        if (e.mgesture.numFingers == 2) {
            const glm::dvec2 c(e.mgesture.x * v.width(), e.mgesture.y * v.height());
            v.pointerUp(c); // the first finger's pan ends: two fingers now
            if (std::abs(e.mgesture.dDist) > 1e-4) v.pinch(c, 1.0 + 3.0 * e.mgesture.dDist);
            if (std::abs(e.mgesture.dTheta) > 1e-4) v.twist(-e.mgesture.dTheta * 180.0 / kPi);
            // Both fingers moving up or down together (no pinch, no turn): tilt, 90° per
            // screen height.
            if (in.lastGestureY >= 0.0 && std::abs(e.mgesture.dDist) < 2e-3 &&
                std::abs(e.mgesture.dTheta) < 2e-3)
                v.tilt((in.lastGestureY - e.mgesture.y) * 90.0);
            in.lastGestureY = e.mgesture.y;
        }
        break;
    case SDL_MOUSEBUTTONDOWN:
        if (in.fingers < 2)
            v.pointerDown({e.button.x * ratio, e.button.y * ratio},
                          e.button.button == SDL_BUTTON_RIGHT);
        break;
    case SDL_MOUSEMOTION:
        if (in.fingers < 2) v.pointerMove({e.motion.x * ratio, e.motion.y * ratio});
        break;
    case SDL_MOUSEBUTTONUP:
        v.pointerUp({e.button.x * ratio, e.button.y * ratio});
        break;
    case SDL_MOUSEWHEEL: // SDL 2.26 puts the pointer's position in the event
        v.wheel({e.wheel.mouseX * ratio, e.wheel.mouseY * ratio}, e.wheel.preciseY);
        break;
    case SDL_KEYDOWN:
        v.key(keyName(e.key.keysym));
        break;
    default:
        break;
    }
}

// A script command as the SDL events a user would cause (window points), one per frame.
Result<std::deque<SDL_Event>> eventsOf(const ScriptCommand &c, const Viewer &v, double ratio,
                                       const std::string &where) {
    std::deque<SDL_Event> out;
    const auto &n = c.numbers;
    auto button = [&](Uint32 type, double x, double y, Uint8 which) {
        SDL_Event e{};
        e.type = type;
        e.button.button = which;
        e.button.x = int(std::lround(x / ratio)), e.button.y = int(std::lround(y / ratio));
        out.push_back(e);
    };
    auto gesture = [&](double x, double y, float dDist, float dTheta) {
        SDL_Event e{};
        e.type = SDL_MULTIGESTURE;
        e.mgesture.numFingers = 2;
        e.mgesture.x = float(x / v.width()), e.mgesture.y = float(y / v.height());
        e.mgesture.dDist = dDist, e.mgesture.dTheta = dTheta;
        out.push_back(e);
    };
    using Op = ScriptCommand::Op;
    switch (c.op) {
    case Op::Drag: {
        const int steps = n.size() > 4 ? int(n[4]) : 10;
        button(SDL_MOUSEBUTTONDOWN, n[0], n[1], SDL_BUTTON_LEFT);
        for (int i = 1; i <= steps; ++i) {
            SDL_Event e{};
            e.type = SDL_MOUSEMOTION;
            e.motion.state = SDL_BUTTON_LMASK;
            e.motion.x = int(std::lround((n[0] + (n[2] - n[0]) * i / steps) / ratio));
            e.motion.y = int(std::lround((n[1] + (n[3] - n[1]) * i / steps) / ratio));
            out.push_back(e);
        }
        button(SDL_MOUSEBUTTONUP, n[2], n[3], SDL_BUTTON_LEFT);
        break;
    }
    case Op::Click:
        button(SDL_MOUSEBUTTONDOWN, n[0], n[1], SDL_BUTTON_LEFT);
        button(SDL_MOUSEBUTTONUP, n[0], n[1], SDL_BUTTON_LEFT);
        break;
    case Op::Wheel: {
        SDL_Event e{};
        e.type = SDL_MOUSEWHEEL;
        e.wheel.y = int(n[2]), e.wheel.preciseY = float(n[2]);
        e.wheel.mouseX = int(std::lround(n[0] / ratio)),
        e.wheel.mouseY = int(std::lround(n[1] / ratio));
        out.push_back(e);
        break;
    }
    case Op::Pinch:
        gesture(n[0], n[1], float((n[2] - 1.0) / 3.0), 0.0f);
        break;
    case Op::Rotate:
        gesture(n[0], n[1], 0.0f, float(-n[2] * kPi / 180.0));
        break;
    case Op::Tilt: // the centre of two fingers moving up by DEG / 90 of the screen
        gesture(n[0], n[1], 0.0f, 0.0f);
        gesture(n[0], n[1] - n[2] / 90.0 * v.height(), 0.0f, 0.0f);
        break;
    case Op::Key: {
        std::string name = c.word == "esc" ? "Escape" : c.word;
        SDL_Event e{};
        e.type = SDL_KEYDOWN;
        e.key.keysym.sym = SDL_GetKeyFromName(name.c_str());
        if (e.key.keysym.sym == SDLK_UNKNOWN)
            return fail(ErrorCode::InvalidArgument, "unknown key '" + c.word + "'", where);
        out.push_back(e);
        break;
    }
    default:
        break;
    }
    return out;
}

Result<void> windowShot(Viewer &v, const std::string &dir, const std::string &name) {
    const int w = v.width(), h = v.height();
    testing::bindWindowFramebuffer();
    inspect(v.map()).renderComplete(w, h);
    v.drawHud();
    const tools::Image colour{w, h, testing::readBoundTopDown(w, h)};
    const tools::Image ids{w, h, inspect(v.map()).renderIds(w, h)};
    const std::string base = (std::filesystem::path(dir) / name).string();
    if (auto ok = tools::writePng(base + ".png", colour); !ok) return ok;
    if (auto ok = tools::writePng(base + "-ids.png", ids); !ok) return ok;
    return writeText(base + ".json", v.stateJson() + "\n");
}

} // namespace

Result<int> runWindow(Viewer &v, platform::SdlWindow &window,
                      const std::vector<ScriptCommand> *script, const std::string &file,
                      const std::string &dump) {
    v.onFullscreen = [&] { window.setFullscreen(!window.fullscreen()); };
    Input in;
    auto resize = [&] {
        int w = 0, h = 0;
        window.drawableSize(w, h);
        v.resize(w, h, window.pixelRatio());
    };
    resize();
    const double ratio = window.pixelRatio(); // window points to framebuffer pixels
    if (script && !dump.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(dump, ec);
        if (ec) return fail(ErrorCode::Io, "cannot create the dump folder: " + ec.message(), dump);
    }
    std::size_t next = 0;      // the script's next command
    long waitFrames = 0;       // frames left of a `wait`
    std::deque<SDL_Event> due; // a command's events, one a frame
    Uint64 last = SDL_GetPerformanceCounter();
    while (!v.quitRequested()) {
        if (script) { // feed the script: one event a frame, a wait's frames, shots at once
            while (due.empty() && waitFrames == 0 && next < script->size()) {
                const ScriptCommand &c = (*script)[next++];
                const std::string where = file + ":" + std::to_string(c.line);
                if (c.op == ScriptCommand::Op::Wait) {
                    waitFrames = std::lround(c.numbers[0] / 1000.0 / kScriptFrameS);
                } else if (c.op == ScriptCommand::Op::Shot) {
                    if (dump.empty())
                        return fail(ErrorCode::InvalidArgument, "shot needs --dump DIR", where);
                    if (auto ok = windowShot(v, dump, c.word); !ok)
                        return tl::unexpected(ok.error());
                } else if (c.op == ScriptCommand::Op::Size) {
                    SDL_SetWindowSize(SDL_GL_GetCurrentWindow(), int(c.numbers[0] / ratio),
                                      int(c.numbers[1] / ratio));
                    resize();
                } else {
                    auto events = eventsOf(c, v, ratio, where);
                    if (!events) return tl::unexpected(events.error());
                    due = std::move(*events);
                }
            }
            if (due.empty() && waitFrames == 0 && next >= script->size()) return 0;
            if (!due.empty()) {
                SDL_PushEvent(&due.front());
                due.pop_front();
            } else if (waitFrames > 0) {
                --waitFrames;
            }
        }
        const Uint64 now = SDL_GetPerformanceCounter();
        const double dt =
            script ? kScriptFrameS : double(now - last) / double(SDL_GetPerformanceFrequency());
        last = now;
        SDL_Event e;
        // Render on demand: an idle map sleeps in the event wait (10 Hz for the kiosk timers).
        bool got = script || v.advance(0.0) ? SDL_PollEvent(&e) : SDL_WaitEventTimeout(&e, 100);
        for (; got; got = SDL_PollEvent(&e)) {
            if (e.type == SDL_QUIT) return 0;
            if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED)
                resize();
            handle(v, e, in, ratio);
        }
        if (v.advance(dt)) {
            testing::bindWindowFramebuffer();
            v.render(script != nullptr);
            window.swap();
        }
    }
    return 0;
}

} // namespace loamap::view
