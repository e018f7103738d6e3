// SPDX-License-Identifier: MIT
#pragma once

#include <loamap/Result.h>

#include <memory>
#include <string>

namespace loamap::platform {

struct SdlWindowOptions {
    std::string title = "loamap";
    int width = 1280; ///< window size in screen coordinates (points)
    int height = 800;
    bool fullscreen = false; ///< desktop full screen
    bool hideCursor = false; ///< kiosks
    bool vsync = true;
};

/**
 * A window with an OpenGL ES 3.0 context on EGL, through SDL2 (Debian libsdl2-dev): the
 * kiosk viewer's display. The context is current on the creating thread; the app's loop polls
 * SDL events itself (this class owns no loop). Fails with an Environment error that says the
 * display cannot be opened (no X11/Wayland server, no GLES 3 through EGL).
 *
 * Thread rules: create, draw and destroy on one thread, the one that polls SDL's events.
 * One window a process: destroying the object leaves SDL's window and context to the process
 * exit (see SdlWindow.cpp).
 */
class SdlWindow {
  public:
    static Result<std::unique_ptr<SdlWindow>> create(const SdlWindowOptions &options);
    ~SdlWindow();
    SdlWindow(const SdlWindow &) = delete;
    SdlWindow &operator=(const SdlWindow &) = delete;

    /** The framebuffer's size in pixels (larger than the window's on high-density screens). */
    void drawableSize(int &width, int &height) const;
    /** Framebuffer pixels per window point. */
    double pixelRatio() const;
    void swap();
    void setFullscreen(bool on);
    bool fullscreen() const noexcept { return mFullscreen; }
    /** A modal message box (errors a kiosk user should see); also works without a window. */
    static void showError(const std::string &title, const std::string &message);

  private:
    SdlWindow() = default;
    struct Sdl;
    std::unique_ptr<Sdl> mSdl;
    bool mFullscreen = false;
};

} // namespace loamap::platform
