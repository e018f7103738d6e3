// SPDX-License-Identifier: MIT
// Roads and areas on stepped terrain: draped vertex by vertex on the smooth surface
// they cut through the treads and float over the risers. In stepped mode they are drawn from
// above into this texture instead, over the region of the city tiles in view, and the terrain
// shader paints it on the surface it draws (treads and risers, at every gamma).
#pragma once

#include "gl/Objects.h"

#include <array>
#include <functional>

namespace loamap {

/** The top-down view matrix of a drape region: x east to the right, y north up, looking down
 *  from above `topM` to below `bottomM` (ortho, clip z in [-1, 1]). */
glm::dmat4 drapeViewProjection(const std::array<double, 4> &regionM, double bottomM, double topM);

/** Bits of the feature kinds the drape texture takes (roads, water, green, woods). */
std::uint32_t drapedKinds();

class DrapeTexture {
  public:
    /** Renders `draw` (with the frame block already set to drapeViewProjection) into the
     *  texture, `sizePx` texels a side (reallocated when it changes), covering `regionM`;
     *  restores the framebuffer that was bound. */
    void render(const std::array<double, 4> &regionM, int sizePx,
                const std::function<void()> &draw);
    const gl::Texture &texture() const { return mColour; }
    const std::array<double, 4> &regionM() const { return mRegion; }
    static constexpr int kMaxSize = 2048; ///< texels per side at most
    /** The texels a side for a viewport: a texel per pixel of it (sqrt(w h), up to a multiple
     *  of 64), 512 .. kMaxSize. */
    static int sizeFor(int width, int height);

  private:
    gl::Framebuffer mFbo{gl::NoCreate};
    gl::Texture mColour{gl::NoCreate};
    gl::Renderbuffer mDepth{gl::NoCreate};
    std::array<double, 4> mRegion{};
    int mSize = 0;
};

} // namespace loamap
