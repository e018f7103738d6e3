// SPDX-License-Identifier: MIT
#pragma once

#include <loamap/Result.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace loamap::platform {

/** Which EGL platform a context came from. */
enum class EglPlatform {
    Device,      ///< EGL_EXT_platform_device: a GPU without a display server
    Surfaceless, ///< EGL_MESA_platform_surfaceless: Mesa (llvmpipe in CI)
    Pbuffer,     ///< the default display with a 1x1 pbuffer
};

/** "device", "surfaceless" or "pbuffer". */
const char *eglPlatformName(EglPlatform platform) noexcept;

/** Parses a name from eglPlatformName(); nullopt for anything else. */
std::optional<EglPlatform> parseEglPlatform(const std::string &name) noexcept;

struct EglContextOptions {
    /** Try only this platform. Unset: the environment variable LOAMAP_EGL_PLATFORM, else
     *  device, then surfaceless, then pbuffer. */
    std::optional<EglPlatform> platform;
    /** Size of the offscreen colour+depth target; 0 creates none (the app binds its own). */
    int width = 0;
    int height = 0;
};

/**
 * A headless OpenGL ES 3.x context, current on the creating thread, with an optional
 * offscreen RGBA8 + depth framebuffer (the render target of tests and tools).
 *
 * Thread rules: use from the thread that created it. Only one EglContext per process at a
 * time: destroying it terminates its EGL display.
 */
class EglContext {
  public:
    /**
     * Creates the context, tries the platforms in order and requests ES 3.0. Fails with an
     * Environment error listing what each platform reported when none works.
     */
    static Result<EglContext> create(const EglContextOptions &options = {});

    EglContext(EglContext &&) noexcept;
    EglContext &operator=(EglContext &&) noexcept;
    ~EglContext();

    EglPlatform platform() const noexcept;
    /** GL_VERSION's major and minor ("OpenGL ES 3.2 Mesa ..." gives 3, 2). */
    int glesMajor() const noexcept;
    int glesMinor() const noexcept;
    /** GL_VERSION and GL_RENDERER strings, for logs. */
    const std::string &versionString() const noexcept;
    const std::string &rendererString() const noexcept;

    /** Makes the context current on this thread again. */
    Result<void> makeCurrent();

    /** Destroys the GL context and makes a new one current on the same display, as an OS does
     *  to an app it sends to the background: every GL object of the old one is gone. The
     *  offscreen target is made again at its size. */
    Result<void> replaceContext();

    /** (Re)creates the offscreen target at `width` x `height` pixels and binds it. */
    Result<void> resizeTarget(int width, int height);
    /** Binds the offscreen target as GL_FRAMEBUFFER and sets the viewport to its size. */
    void bindTarget() const;
    /** GL name of the offscreen framebuffer (0 when none). */
    unsigned framebuffer() const noexcept;
    int width() const noexcept;
    int height() const noexcept;

    /**
     * Reads the offscreen target back as RGBA8, rows top-down (row 0 is the top of the
     * image), width*height*4 bytes. Finishes pending GL work first.
     */
    std::vector<std::uint8_t> readRgba() const;

    /** Opaque EGL state (defined in EglContext.cpp). */
    struct Impl;

  private:
    explicit EglContext(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> mImpl;
};

} // namespace loamap::platform
