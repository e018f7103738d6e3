// SPDX-License-Identifier: MIT
#include "gl/Draw.h"

#include <loamap/testing/GlFrame.h>

namespace loamap::testing {

void bindWindowFramebuffer() { gl::bindFramebuffer(0); }

void finishGl() { gl::finish(); }

std::vector<std::uint8_t> readBoundTopDown(int width, int height) {
    return gl::readBoundTopDown(width, height);
}

void withContextGone(const std::function<void()> &drop) {
    const gl::ContextLostScope gone;
    drop();
}

} // namespace loamap::testing
