// SPDX-License-Identifier: MIT
#include <loamap/platform/EglContext.h>
#include <loamap/platform/SoftwareHeap.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <utility>

namespace loamap::platform {

namespace {

bool hasExtension(const char *list, std::string_view name) {
    if (list == nullptr) return false;
    std::string_view all(list);
    std::size_t pos = 0;
    while ((pos = all.find(name, pos)) != std::string_view::npos) {
        bool startOk = pos == 0 || all[pos - 1] == ' ';
        bool endOk = pos + name.size() == all.size() || all[pos + name.size()] == ' ';
        if (startOk && endOk) return true;
        pos += name.size();
    }
    return false;
}

std::string eglErrorName(EGLint e) {
    switch (e) {
    case EGL_SUCCESS:
        return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
        return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
        return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
        return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
        return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
        return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
        return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
        return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
        return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
        return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
        return "EGL_BAD_SURFACE";
    default: {
        char buf[32];
        std::snprintf(buf, sizeof buf, "EGL error 0x%x", static_cast<unsigned>(e));
        return buf;
    }
    }
}

} // namespace

const char *eglPlatformName(EglPlatform platform) noexcept {
    switch (platform) {
    case EglPlatform::Device:
        return "device";
    case EglPlatform::Surfaceless:
        return "surfaceless";
    case EglPlatform::Pbuffer:
        return "pbuffer";
    }
    return "unknown";
}

std::optional<EglPlatform> parseEglPlatform(const std::string &name) noexcept {
    for (EglPlatform p : {EglPlatform::Device, EglPlatform::Surfaceless, EglPlatform::Pbuffer}) {
        if (name == eglPlatformName(p)) return p;
    }
    return std::nullopt;
}

struct EglContext::Impl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    EGLSurface surface = EGL_NO_SURFACE;
    EGLConfig config = nullptr;
    EglPlatform platform = EglPlatform::Surfaceless;
    int major = 0;
    int minor = 0;
    std::string version;
    std::string renderer;
    // Offscreen target. Raw GL on purpose: platform/ sits below the runtime and must not
    // depend on it; this is the only GL object code outside runtime/src/gl/.
    GLuint fbo = 0;
    GLuint color = 0;
    GLuint depth = 0;
    int width = 0;
    int height = 0;

    void destroyTarget() {
        if (fbo) glDeleteFramebuffers(1, &fbo);
        if (color) glDeleteRenderbuffers(1, &color);
        if (depth) glDeleteRenderbuffers(1, &depth);
        fbo = color = depth = 0;
        width = height = 0;
    }

    ~Impl() {
        if (context != EGL_NO_CONTEXT) {
            destroyTarget();
            eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            eglDestroyContext(display, context);
        }
        if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
        if (display != EGL_NO_DISPLAY) eglTerminate(display);
        eglReleaseThread();
    }
};

namespace {

using GetPlatformDisplay = PFNEGLGETPLATFORMDISPLAYEXTPROC;

// Opens a display for `platform`; fills `why` when there is none.
EGLDisplay openDisplay(EglPlatform platform, std::string &why) {
    const char *client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto getPlatformDisplay =
        reinterpret_cast<GetPlatformDisplay>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    switch (platform) {
    case EglPlatform::Device: {
        if (!hasExtension(client, "EGL_EXT_platform_device") || !getPlatformDisplay) {
            why = "EGL_EXT_platform_device not supported";
            return EGL_NO_DISPLAY;
        }
        auto queryDevices =
            reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
        if (!queryDevices) {
            why = "eglQueryDevicesEXT missing";
            return EGL_NO_DISPLAY;
        }
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        if (!queryDevices(16, devices, &count) || count == 0) {
            why = "no EGL devices";
            return EGL_NO_DISPLAY;
        }
        auto queryDeviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
            eglGetProcAddress("eglQueryDeviceStringEXT"));
        // Prefer a hardware device: Mesa lists its software rasterizer as a device too
        // (EGL_MESA_device_software), and the surfaceless path covers that one.
        for (EGLint i = 0; i < count; ++i) {
            const char *ext =
                queryDeviceString ? queryDeviceString(devices[i], EGL_EXTENSIONS) : "";
            if (hasExtension(ext, "EGL_MESA_device_software")) continue;
            EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
            if (d != EGL_NO_DISPLAY) return d;
        }
        why = "no hardware EGL device (only software devices)";
        return EGL_NO_DISPLAY;
    }
    case EglPlatform::Surfaceless:
        if (!hasExtension(client, "EGL_MESA_platform_surfaceless") || !getPlatformDisplay) {
            why = "EGL_MESA_platform_surfaceless not supported";
            return EGL_NO_DISPLAY;
        }
        return getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    case EglPlatform::Pbuffer:
        return eglGetDisplay(EGL_DEFAULT_DISPLAY);
    }
    return EGL_NO_DISPLAY;
}

Result<std::unique_ptr<EglContext::Impl>> tryPlatform(EglPlatform platform) {
    std::string why;
    auto impl = std::make_unique<EglContext::Impl>();
    impl->platform = platform;
    impl->display = openDisplay(platform, why);
    if (impl->display == EGL_NO_DISPLAY) {
        if (why.empty()) why = "no display (" + eglErrorName(eglGetError()) + ")";
        return fail(ErrorCode::Environment, why);
    }
    EGLint maj = 0, min = 0;
    if (!eglInitialize(impl->display, &maj, &min)) {
        std::string e = "eglInitialize failed: " + eglErrorName(eglGetError());
        impl->display = EGL_NO_DISPLAY; // never initialised: nothing to terminate
        return fail(ErrorCode::Environment, e);
    }
    if (!eglBindAPI(EGL_OPENGL_ES_API))
        return fail(ErrorCode::Environment,
                    "eglBindAPI(ES) failed: " + eglErrorName(eglGetError()));

    const EGLint configAttribs[] = {EGL_SURFACE_TYPE,
                                    EGL_PBUFFER_BIT,
                                    EGL_RENDERABLE_TYPE,
                                    EGL_OPENGL_ES3_BIT,
                                    EGL_RED_SIZE,
                                    8,
                                    EGL_GREEN_SIZE,
                                    8,
                                    EGL_BLUE_SIZE,
                                    8,
                                    EGL_ALPHA_SIZE,
                                    8,
                                    EGL_NONE};
    EGLConfig config = nullptr;
    EGLint numConfigs = 0;
    if (!eglChooseConfig(impl->display, configAttribs, &config, 1, &numConfigs) || numConfigs == 0)
        return fail(ErrorCode::Environment, "no EGL config with ES3 + pbuffer + RGBA8");

    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0,
                                     EGL_NONE};
    impl->config = config;
    impl->context = eglCreateContext(impl->display, config, EGL_NO_CONTEXT, contextAttribs);
    if (impl->context == EGL_NO_CONTEXT)
        return fail(ErrorCode::Environment,
                    "eglCreateContext(ES 3.0) failed: " + eglErrorName(eglGetError()));

    const char *dispExt = eglQueryString(impl->display, EGL_EXTENSIONS);
    if (platform == EglPlatform::Pbuffer || !hasExtension(dispExt, "EGL_KHR_surfaceless_context")) {
        const EGLint pbAttribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
        impl->surface = eglCreatePbufferSurface(impl->display, config, pbAttribs);
        if (impl->surface == EGL_NO_SURFACE)
            return fail(ErrorCode::Environment,
                        "eglCreatePbufferSurface failed: " + eglErrorName(eglGetError()));
    }
    if (!eglMakeCurrent(impl->display, impl->surface, impl->surface, impl->context))
        return fail(ErrorCode::Environment,
                    "eglMakeCurrent failed: " + eglErrorName(eglGetError()));

    const char *version = reinterpret_cast<const char *>(glGetString(GL_VERSION));
    const char *renderer = reinterpret_cast<const char *>(glGetString(GL_RENDERER));
    impl->version = version ? version : "";
    impl->renderer = renderer ? renderer : "";
    keepHeapForSoftwareGl(impl->renderer);
    if (std::sscanf(impl->version.c_str(), "OpenGL ES %d.%d", &impl->major, &impl->minor) != 2 ||
        impl->major < 3)
        return fail(ErrorCode::Environment,
                    "context is not OpenGL ES 3.x: '" + impl->version + "'");
    return impl;
}

} // namespace

Result<EglContext> EglContext::create(const EglContextOptions &options) {
    std::vector<EglPlatform> order = {EglPlatform::Device, EglPlatform::Surfaceless,
                                      EglPlatform::Pbuffer};
    if (options.platform) {
        order = {*options.platform};
    } else if (const char *env = std::getenv("LOAMAP_EGL_PLATFORM"); env && *env) {
        auto p = parseEglPlatform(env);
        if (!p)
            return fail(ErrorCode::InvalidArgument,
                        std::string("LOAMAP_EGL_PLATFORM='") + env +
                            "' is not one of device, surfaceless, pbuffer");
        order = {*p};
    }
    std::string report;
    for (EglPlatform p : order) {
        auto impl = tryPlatform(p);
        if (impl) {
            EglContext ctx(std::move(*impl));
            if (options.width > 0 && options.height > 0) {
                if (auto r = ctx.resizeTarget(options.width, options.height); !r)
                    return tl::unexpected(r.error());
            }
            return ctx;
        }
        report += std::string("\n  ") + eglPlatformName(p) + ": " + impl.error().message;
    }
    return fail(ErrorCode::Environment, "no EGL display gave an OpenGL ES 3 context:" + report);
}

EglContext::EglContext(std::unique_ptr<Impl> impl) : mImpl(std::move(impl)) {}
EglContext::EglContext(EglContext &&) noexcept = default;
EglContext &EglContext::operator=(EglContext &&) noexcept = default;
EglContext::~EglContext() = default;

EglPlatform EglContext::platform() const noexcept { return mImpl->platform; }
int EglContext::glesMajor() const noexcept { return mImpl->major; }
int EglContext::glesMinor() const noexcept { return mImpl->minor; }
const std::string &EglContext::versionString() const noexcept { return mImpl->version; }
const std::string &EglContext::rendererString() const noexcept { return mImpl->renderer; }
unsigned EglContext::framebuffer() const noexcept { return mImpl->fbo; }
int EglContext::width() const noexcept { return mImpl->width; }
int EglContext::height() const noexcept { return mImpl->height; }

Result<void> EglContext::makeCurrent() {
    if (!eglMakeCurrent(mImpl->display, mImpl->surface, mImpl->surface, mImpl->context))
        return fail(ErrorCode::Environment,
                    "eglMakeCurrent failed: " + eglErrorName(eglGetError()));
    return {};
}

Result<void> EglContext::replaceContext() {
    Impl &d = *mImpl;
    const int width = d.width, height = d.height;
    d.fbo = d.color = d.depth = 0; // the old context's names: gone with it
    d.width = d.height = 0;
    eglMakeCurrent(d.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(d.display, d.context);
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
    d.context = eglCreateContext(d.display, d.config, EGL_NO_CONTEXT, attribs);
    if (d.context == EGL_NO_CONTEXT)
        return fail(ErrorCode::Environment,
                    "eglCreateContext(ES 3.0) failed: " + eglErrorName(eglGetError()));
    if (auto ok = makeCurrent(); !ok) return ok;
    if (width > 0 && height > 0) return resizeTarget(width, height);
    return {};
}

Result<void> EglContext::resizeTarget(int width, int height) {
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
        return fail(ErrorCode::InvalidArgument, "target size " + std::to_string(width) + "x" +
                                                    std::to_string(height) + " out of range");
    Impl &d = *mImpl;
    d.destroyTarget();
    glGenFramebuffers(1, &d.fbo);
    glGenRenderbuffers(1, &d.color);
    glGenRenderbuffers(1, &d.depth);
    glBindRenderbuffer(GL_RENDERBUFFER, d.color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, d.depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, d.fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, d.color);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              d.depth);
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        d.destroyTarget();
        return fail(ErrorCode::Environment,
                    "offscreen framebuffer incomplete (status " + std::to_string(status) + ")");
    }
    d.width = width;
    d.height = height;
    glViewport(0, 0, width, height);
    return {};
}

void EglContext::bindTarget() const {
    glBindFramebuffer(GL_FRAMEBUFFER, mImpl->fbo);
    glViewport(0, 0, mImpl->width, mImpl->height);
}

std::vector<std::uint8_t> EglContext::readRgba() const {
    const Impl &d = *mImpl;
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(d.width) * d.height * 4);
    if (pixels.empty()) return pixels;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, d.fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, d.width, d.height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    // GL rows run bottom-up; images are stored top-down.
    const std::size_t row = static_cast<std::size_t>(d.width) * 4;
    std::vector<std::uint8_t> tmp(row);
    for (int y = 0; y < d.height / 2; ++y) {
        std::uint8_t *a = pixels.data() + static_cast<std::size_t>(y) * row;
        std::uint8_t *b = pixels.data() + static_cast<std::size_t>(d.height - 1 - y) * row;
        std::memcpy(tmp.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, tmp.data(), row);
    }
    return pixels;
}

} // namespace loamap::platform
