// SPDX-License-Identifier: MIT
// The γ lens (thesis 5.4): a soft-edged disc rasterized into a 256x256 R8 texture over the
// terrain's bounds, read with bilinear filtering by terrain.vert. Rebuilt only when the lens
// changes; the texels are a pure function of the lens (lensTexels), tested without GL.
#pragma once

#include "gl/Objects.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace loamap {

struct Lens {
    glm::dvec2 centreEnu{0.0};
    double radiusM = 0.0;
    double softnessM = 0.0;
    bool operator==(const Lens &) const = default;
};

inline constexpr int kLensTexels = 256;

/** kLensTexels² values, 255 inside the lens, 0 outside, a linear edge `softnessM` wide. */
std::vector<std::uint8_t> lensTexels(const Lens &lens, const std::array<float, 4> &boundsM);

class LensMask {
  public:
    /** Re-rasterizes only when the lens or the bounds differ from the last call; returns true
     *  when it did. */
    bool update(const Lens &lens, const std::array<float, 4> &boundsM);
    const gl::Texture &texture() const noexcept { return mTexture; }

  private:
    Lens mLens;
    std::array<float, 4> mBounds{};
    gl::Texture mTexture{gl::NoCreate};
};

} // namespace loamap
