// SPDX-License-Identifier: MIT
#pragma once

#include "Gl.h"

#include <utility>

namespace loamap::gl {

/** Tag for constructors that touch no GL (Magnum's NoCreate). */
struct NoCreateT {
    explicit constexpr NoCreateT() = default;
};
inline constexpr NoCreateT NoCreate{};

namespace detail {
inline thread_local int contextLostDepth = 0;
} // namespace detail

/**
 * While one lives on this thread, a GL object that dies forgets its name without calling GL:
 * the context that made it is gone (Android's onPause, WebGL's webglcontextlost), and so are its
 * objects. The renderer drops its GL state inside one when the app reports the loss.
 */
class ContextLostScope {
  public:
    ContextLostScope() noexcept { ++detail::contextLostDepth; }
    ~ContextLostScope() { --detail::contextLostDepth; }
    ContextLostScope(const ContextLostScope &) = delete;
    ContextLostScope &operator=(const ContextLostScope &) = delete;
};

/**
 * Move-only owner of one GL object name. `Deleter::destroy(GLuint)` frees it. An object made
 * with `wrap()` does not own its name and never deletes it (an app's framebuffer, say).
 * Must be created and destroyed on the thread that has the GL context current.
 */
template <typename Deleter> class Handle {
  public:
    explicit Handle(NoCreateT) noexcept {}
    Handle(const Handle &) = delete;
    Handle &operator=(const Handle &) = delete;
    Handle(Handle &&other) noexcept
        : mId(std::exchange(other.mId, 0)), mOwned(std::exchange(other.mOwned, false)) {}
    Handle &operator=(Handle &&other) noexcept {
        if (this != &other) {
            reset();
            mId = std::exchange(other.mId, 0);
            mOwned = std::exchange(other.mOwned, false);
        }
        return *this;
    }
    ~Handle() { reset(); }

    GLuint id() const noexcept { return mId; }
    explicit operator bool() const noexcept { return mId != 0; }

    /** Gives the name up without deleting it; the caller owns it afterwards. */
    GLuint release() noexcept {
        mOwned = false;
        return std::exchange(mId, 0);
    }

  protected:
    Handle(GLuint id, bool owned) noexcept : mId(id), mOwned(owned) {}
    void reset() noexcept {
        if (mId != 0 && mOwned && detail::contextLostDepth == 0) Deleter::destroy(mId);
        mId = 0;
        mOwned = false;
    }

  private:
    GLuint mId = 0;
    bool mOwned = false;
};

} // namespace loamap::gl
