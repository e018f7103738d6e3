// SPDX-License-Identifier: MIT
#include "LensMask.h"

#include <algorithm>
#include <cmath>

namespace loamap {

std::vector<std::uint8_t> lensTexels(const Lens &lens, const std::array<float, 4> &b) {
    constexpr int N = kLensTexels;
    std::vector<std::uint8_t> px(std::size_t(N) * N);
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) {
            const double x = b[0] + (b[2] - b[0]) * (i + 0.5) / N,
                         y = b[1] + (b[3] - b[1]) * (j + 0.5) / N;
            const double d = glm::distance(glm::dvec2(x, y), lens.centreEnu);
            const double v = std::clamp((lens.radiusM + 0.5 * lens.softnessM - d) /
                                            std::max(lens.softnessM, 1e-3),
                                        0.0, 1.0);
            px[std::size_t(j) * N + std::size_t(i)] = std::uint8_t(std::lround(v * 255.0));
        }
    return px;
}

bool LensMask::update(const Lens &lens, const std::array<float, 4> &boundsM) {
    if (mTexture && lens == mLens && boundsM == mBounds) return false;
    mLens = lens;
    mBounds = boundsM;
    const std::vector<std::uint8_t> px = lensTexels(lens, boundsM);
    mTexture = gl::Texture();
    gl::Texture::setTightUnpacking();
    mTexture.image2D(GL_R8, kLensTexels, kLensTexels, GL_RED, GL_UNSIGNED_BYTE, px.data());
    mTexture.setFilter(GL_LINEAR, GL_LINEAR);
    mTexture.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    return true;
}

} // namespace loamap
