// SPDX-License-Identifier: MIT
// Per-object deformation for the active landmarks (thesis 4.5.2), one RGBA32F texel per
// feature id (translation x, y, scale, clip flag), read by chunks/landmark_enhancement.glsl.
// compute() is pure; upload() sends the rows that changed.
#pragma once

#include "gl/Objects.h"
#include "scene/FeatureTable.h"

#include <loamap/Landmarks.h>
#include <loamap/MapOptions.h>

#include <cstdint>
#include <vector>

namespace loamap {

class DeformationTexture {
  public:
    explicit DeformationTexture(std::uint32_t idCount);

    /** Resets last frame's texels and writes this frame's: landmarks scale about their
     *  centroid and move by their offset; buildings and woods whose centre lies in a zone move
     *  and shrink (translations averaged, scales multiplied over zones); blocks are flagged for
     *  clipping (or squeezed like buildings when clipping is off). */
    void compute(const std::vector<LandmarkState> &active, const FeatureTable &features,
                 const LandmarkOptions &options);

    /** The texel of `id`: translation x, y, scale, clip flag. */
    const float *texel(std::uint32_t id) const { return &mTexels[std::size_t(id) * 4]; }
    /** Ids not at identity. */
    const std::vector<std::uint32_t> &touched() const noexcept { return mTouched; }

    /** Creates the texture on first use, then uploads the dirty rows (render thread). */
    void upload();
    const gl::Texture &texture() const noexcept { return mTexture; }

  private:
    void mark(std::uint32_t id);

    int mRows = 1;
    std::vector<float> mTexels;
    std::vector<std::uint32_t> mTouched;
    int mDirtyLo = 0, mDirtyHi = -1;
    gl::Texture mTexture{gl::NoCreate};
};

} // namespace loamap
