// SPDX-License-Identifier: MIT
#include "FeatureStatePass.h"

#include "gl/Draw.h"
#include "gl/Interface.h"

#include <algorithm>

namespace loamap {

FeatureStatePass::FeatureStatePass(std::uint32_t idCount)
    : mCount(std::max<std::uint32_t>(idCount, 1)),
      mRows(int((mCount + LOAMAP_FEATURE_TEX_WIDTH - 1) / LOAMAP_FEATURE_TEX_WIDTH)) {
    // RGBA16UI is colour-renderable in ES 3.0; integer textures are read with texelFetch.
    mTexture.image2D(GL_RGBA16UI, LOAMAP_FEATURE_TEX_WIDTH, mRows, GL_RGBA_INTEGER,
                     GL_UNSIGNED_SHORT, nullptr);
    mTexture.setFilter(GL_NEAREST, GL_NEAREST);
    mTexture.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    const GLuint previous = gl::boundFramebuffer(); // creating the FBO binds it
    mFbo = gl::Framebuffer();
    mFbo.attach(GL_COLOR_ATTACHMENT0, mTexture);
    gl::bindFramebuffer(previous);
}

void FeatureStatePass::update(const gl::Program &program, const gl::Texture &features,
                              const gl::Texture &lensFields) {
    const GLuint previous = gl::boundFramebuffer();
    const gl::Viewport viewport = gl::currentViewport();
    mFbo.bind();
    gl::setViewport({0, 0, LOAMAP_FEATURE_TEX_WIDTH, mRows});
    gl::setPlainWriteState();
    program.use();
    program.set("u_featureCount", int(mCount));
    program.setTexture("u_features", features, LOAMAP_TEX_FEATURES);
    program.setTexture("u_lensFields", lensFields, LOAMAP_TEX_LENS_FIELDS);
    gl::drawFullScreenTriangle(mVao);
    gl::bindFramebuffer(previous);
    gl::setViewport(viewport);
    gl::setPassState(gl::PassState::Opaque);
}

} // namespace loamap
