// SPDX-License-Identifier: MIT
#include "ShadowMap.h"

#include "gl/Draw.h"
#include "gl/Interface.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace loamap {

namespace {

void allocateDepth(gl::Texture &t, int size, const void *pixels) {
    t = gl::Texture();
    t.image2D(GL_DEPTH_COMPONENT24, size, size, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, pixels);
    t.setFilter(GL_LINEAR, GL_LINEAR); // with the comparison: four taps blended
    t.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    t.setDepthCompare();
}

} // namespace

SunView sunView(glm::dvec3 towardsSun, glm::dvec2 centre, double radiusM, double bottomM,
                double topM, int sizePx) {
    const glm::dvec3 l = glm::normalize(towardsSun);
    // A fixed frame for the sun (a rotation only), so that snapping in it is stable.
    const glm::dvec3 up = std::abs(l.z) > 0.99 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(0, 0, 1);
    const glm::dmat4 view = glm::lookAt(l, glm::dvec3(0.0), up);
    const double step = radiusM / 16.0;
    const glm::dvec2 c = glm::round(centre / step) * step;
    // The cylinder's two rims in the sun's frame.
    glm::dvec3 lo(1e300), hi(-1e300);
    for (int k = 0; k < 32; ++k) {
        const double a = k * (2.0 * M_PI / 32.0);
        // The polygon circumscribes the circle: its corners are 1 / cos(pi / 32) out.
        const double r = radiusM / std::cos(M_PI / 32.0);
        for (const double z : {bottomM, topM}) {
            const glm::dvec3 p(view *
                               glm::dvec4(c.x + r * std::cos(a), c.y + r * std::sin(a), z, 1.0));
            lo = glm::min(lo, p), hi = glm::max(hi, p);
        }
    }
    // Whole texels: the window's size follows only the radius, its corner the texel grid.
    const double side = std::max(hi.x - lo.x, hi.y - lo.y);
    const double texel = side / std::max(sizePx - 2, 1); // a texel to spare at each side
    const glm::dvec2 mid = 0.5 * (glm::dvec2(lo) + glm::dvec2(hi));
    const glm::dvec2 corner = glm::floor((mid - 0.5 * side) / texel) * texel - texel;
    const double extent = texel * sizePx;
    // View space looks down -z: near and far are the negated extremes, 1 m to spare.
    const glm::dmat4 proj = glm::ortho(corner.x, corner.x + extent, corner.y, corner.y + extent,
                                       -hi.z - 1.0, -lo.z + 1.0);
    SunView v;
    v.viewProj = proj * view;
    const glm::dmat4 toUnit = glm::translate(glm::dmat4(1.0), glm::dvec3(0.5)) *
                              glm::scale(glm::dmat4(1.0), glm::dvec3(0.5));
    v.lookup = toUnit * v.viewProj;
    v.disc = {c.x, c.y, radiusM};
    v.texelM = texel;
    return v;
}

double shadowRadiusM(double distanceM, double capM) {
    const double quarterOctaves = std::ceil(4.0 * std::log2(std::max(2.0 * distanceM, 1.0)));
    return std::min(std::exp2(quarterOctaves / 4.0), capM);
}

ShadowMap::ShadowMap() {
    const std::uint32_t far = 0xFFFFFFFFu; // depth 1: nothing casts
    allocateDepth(mLit, 1, &far);
}

int ShadowMap::sizeFor(int width, int height) {
    const double texels = 1.5 * std::sqrt(double(std::max(width, 1)) * double(std::max(height, 1)));
    return std::clamp(int(std::ceil(texels / 64.0)) * 64, 512, kMaxSize);
}

void ShadowMap::render(int sizePx, const std::function<void()> &draw) {
    const GLuint previous = gl::boundFramebuffer(); // before creating: attaching binds ours
    if (!mFbo || sizePx != mSize) {
        mSize = sizePx;
        allocateDepth(mMap, mSize, nullptr);
        mFbo = gl::Framebuffer();
        mFbo.attach(GL_DEPTH_ATTACHMENT, mMap);
        mFbo.depthOnly();
    }
    mLit.bind(LOAMAP_TEX_SHADOW); // the map being drawn is not sampled meanwhile
    mFbo.bind();
    gl::beginOpaqueFrame(mSize, mSize, glm::vec4(0.0f));
    gl::setPassState(gl::PassState::ShadowCaster);
    draw();
    gl::setPassState(gl::PassState::Opaque);
    gl::bindFramebuffer(previous);
}

} // namespace loamap
