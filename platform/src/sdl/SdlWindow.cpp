// SPDX-License-Identifier: MIT
#include <loamap/platform/SdlWindow.h>
#include <loamap/platform/SoftwareHeap.h>

#include <SDL.h>

namespace loamap::platform {

struct SdlWindow::Sdl {
    SDL_Window *window = nullptr;
    SDL_GLContext context = nullptr;
    // Window, context and video subsystem live until the process exits (one window a
    // process, like Headless::forProcess): destroying the last GL window makes SDL unload the
    // EGL and GLES libraries it opened, and their process-lifetime allocations would then look
    // like leaks from an unknown module to LeakSanitizer (the ASan part of CI), not Mesa's.
    // The OS frees them at exit.
    ~Sdl() = default;
};

Result<std::unique_ptr<SdlWindow>> SdlWindow::create(const SdlWindowOptions &o) {
    SDL_SetHint(SDL_HINT_OPENGL_ES_DRIVER, "1"); // GLES through EGL, not GLX
    SDL_SetHint(SDL_HINT_VIDEO_X11_FORCE_EGL, "1");
    if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0)
        return fail(ErrorCode::Environment, std::string("cannot open a display: ") +
                                                SDL_GetError() +
                                                " (no window system; use --headless)");
    std::unique_ptr<SdlWindow> w(new SdlWindow());
    w->mSdl = std::make_unique<Sdl>();
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_ES);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 0);
    SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI;
    if (o.fullscreen) flags |= SDL_WINDOW_FULLSCREEN_DESKTOP;
    w->mSdl->window = SDL_CreateWindow(o.title.c_str(), SDL_WINDOWPOS_CENTERED,
                                       SDL_WINDOWPOS_CENTERED, o.width, o.height, flags);
    if (!w->mSdl->window)
        return fail(ErrorCode::Environment, std::string("cannot open a window: ") + SDL_GetError());
    w->mSdl->context = SDL_GL_CreateContext(w->mSdl->window);
    if (!w->mSdl->context)
        return fail(ErrorCode::Environment,
                    std::string("no OpenGL ES 3.0 context on EGL: ") + SDL_GetError());
    // GL_RENDERER through SDL's loader: a kiosk on llvmpipe keeps its heap (SoftwareHeap.h).
    using GetString = const unsigned char *(*)(unsigned);
    if (auto getString = reinterpret_cast<GetString>(SDL_GL_GetProcAddress("glGetString")))
        if (const unsigned char *r = getString(0x1F01 /* GL_RENDERER */))
            keepHeapForSoftwareGl(reinterpret_cast<const char *>(r));
    SDL_GL_SetSwapInterval(o.vsync ? 1 : 0);
    if (o.hideCursor) SDL_ShowCursor(SDL_DISABLE);
    w->mFullscreen = o.fullscreen;
    return w;
}

SdlWindow::~SdlWindow() = default;

void SdlWindow::drawableSize(int &width, int &height) const {
    SDL_GL_GetDrawableSize(mSdl->window, &width, &height);
}

double SdlWindow::pixelRatio() const {
    int w = 0, h = 0, pw = 0, ph = 0;
    SDL_GetWindowSize(mSdl->window, &w, &h);
    SDL_GL_GetDrawableSize(mSdl->window, &pw, &ph);
    return w > 0 ? double(pw) / w : 1.0;
}

void SdlWindow::swap() { SDL_GL_SwapWindow(mSdl->window); }

void SdlWindow::setFullscreen(bool on) {
    SDL_SetWindowFullscreen(mSdl->window, on ? SDL_WINDOW_FULLSCREEN_DESKTOP : 0);
    mFullscreen = on;
}

void SdlWindow::showError(const std::string &title, const std::string &message) {
    SDL_ShowSimpleMessageBox(SDL_MESSAGEBOX_ERROR, title.c_str(), message.c_str(), nullptr);
}

} // namespace loamap::platform
