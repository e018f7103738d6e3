// SPDX-License-Identifier: MIT
// The per-feature LOA state: what the LOA choice and the generalization lenses
// decide for each feature (alpha, growth, lens membership) is the same at all its vertices,
// so one fragment per feature computes it each frame (feature_state.frag) into an RGBA16UI
// texture that the city programs read per vertex (chunks/feature_state.glsl). Lenses then
// cost a fragment per feature, not their work at every vertex, and moving one is a uniform.
#pragma once

#include "gl/Objects.h"

#include <cstdint>

namespace loamap {

class FeatureStatePass {
  public:
    /** Needs a current GL context. `idCount`: one past the largest feature id. */
    explicit FeatureStatePass(std::uint32_t idCount);
    /** Recomputes every feature's state with `program` (feature_state); the LOA and lens
     *  blocks are bound by the caller. Restores the framebuffer, viewport and pass state. */
    void update(const gl::Program &program, const gl::Texture &features,
                const gl::Texture &lensFields);
    const gl::Texture &texture() const noexcept { return mTexture; }

  private:
    std::uint32_t mCount;
    int mRows;
    gl::Texture mTexture;
    gl::Framebuffer mFbo{gl::NoCreate};
    gl::VertexArray mVao;
};

} // namespace loamap
