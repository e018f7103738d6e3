// SPDX-License-Identifier: MIT
#include "IdPass.h"

#include "gl/Draw.h"

#include <algorithm>

namespace loamap {

GLuint IdPass::begin(int width, int height) {
    const GLuint previous = gl::boundFramebuffer();
    if (mWidth != width || mHeight != height || !mFbo) {
        mFbo = gl::Framebuffer();
        mColor = gl::Renderbuffer(GL_RGBA8, width, height);
        mDepth = gl::Renderbuffer(GL_DEPTH_COMPONENT24, width, height);
        mFbo.attach(GL_COLOR_ATTACHMENT0, mColor);
        mFbo.attach(GL_DEPTH_ATTACHMENT, mDepth);
        mWidth = width;
        mHeight = height;
    }
    mFbo.bind();
    gl::beginOpaqueFrame(width, height, glm::vec4(0.0f)); // id 0 = nothing
    return previous;
}

void IdPass::end(GLuint previous) { gl::bindFramebuffer(previous); }

std::uint32_t IdPass::idAt(int x, int y) const {
    const std::vector<std::uint8_t> px = gl::readPixels(mFbo, x, mHeight - 1 - y, 1, 1);
    return decodeId(px.data());
}

std::pair<std::uint32_t, std::uint32_t> IdPass::packIdAt(int x, int y) const {
    const std::vector<std::uint8_t> px = gl::readPixels(mFbo, x, mHeight - 1 - y, 1, 1);
    const std::uint32_t id = decodeId(px.data());
    return {id ? decodePack(px.data()) : 0u, id};
}

std::vector<std::uint8_t> IdPass::readAll() const {
    const std::vector<std::uint8_t> px = gl::readPixels(mFbo, 0, 0, mWidth, mHeight);
    const std::size_t row = std::size_t(mWidth) * 4;
    std::vector<std::uint8_t> flipped(px.size());
    for (int r = 0; r < mHeight; ++r)
        std::copy_n(px.data() + std::size_t(mHeight - 1 - r) * row, row,
                    flipped.data() + std::size_t(r) * row);
    return flipped;
}

} // namespace loamap
