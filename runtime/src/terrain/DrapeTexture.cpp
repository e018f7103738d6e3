// SPDX-License-Identifier: MIT
#include "DrapeTexture.h"

#include "gl/Draw.h"
#include "gl/Interface.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace loamap {

glm::dmat4 drapeViewProjection(const std::array<double, 4> &r, double bottomM, double topM) {
    // Ortho: x0..x1, y0..y1; the eye above topM looking down, so near = the highest ground.
    const double eyeZ = topM + 10.0;
    const glm::dmat4 view = glm::lookAt(glm::dvec3(0.0, 0.0, eyeZ), glm::dvec3(0.0, 0.0, 0.0),
                                        glm::dvec3(0.0, 1.0, 0.0));
    const glm::dmat4 proj = glm::ortho(r[0], r[2], r[1], r[3], 1.0, eyeZ - bottomM + 10.0);
    return proj * view;
}

std::uint32_t drapedKinds() {
    return (1u << LOAMAP_KIND_ROAD) | (1u << LOAMAP_KIND_WATER) | (1u << LOAMAP_KIND_GREEN) |
           (1u << LOAMAP_KIND_WOOD);
}

int DrapeTexture::sizeFor(int width, int height) {
    // As many texels as the view has pixels: the drape is fitted to the ground in view, so its
    // texels follow the view (a fill-bound GPU pays per texel: 2048² cost 2.7x the smooth
    // frame on llvmpipe, this about 1.3x). GLES 3 renders to any size; a multiple of 64
    // keeps the allocation tidy.
    const double texels = std::sqrt(double(std::max(width, 1)) * double(std::max(height, 1)));
    return std::clamp(int(std::ceil(texels / 64.0)) * 64, 512, kMaxSize);
}

void DrapeTexture::render(const std::array<double, 4> &regionM, int sizePx,
                          const std::function<void()> &draw) {
    const GLuint previous = gl::boundFramebuffer(); // before creating: attaching binds ours
    if (!mFbo || sizePx != mSize) {
        mSize = sizePx;
        mColour = gl::Texture();
        mColour.image2D(GL_RGBA8, mSize, mSize, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        mColour.setFilter(GL_LINEAR, GL_LINEAR);
        mColour.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
        mDepth = gl::Renderbuffer(GL_DEPTH_COMPONENT24, mSize, mSize);
        mFbo = gl::Framebuffer();
        mFbo.attach(GL_COLOR_ATTACHMENT0, mColour);
        mFbo.attach(GL_DEPTH_ATTACHMENT, mDepth);
    }
    mRegion = regionM;
    mFbo.bind();
    gl::beginOpaqueFrame(mSize, mSize, glm::vec4(0.0f)); // nothing draped: alpha 0
    draw();
    gl::bindFramebuffer(previous);
}

} // namespace loamap
