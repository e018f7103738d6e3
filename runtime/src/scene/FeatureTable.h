// SPDX-License-Identifier: MIT
// Per-feature data (thesis Table 4.2) on the CPU and as the feature texture the shaders read
// (chunks/feature.glsl), plus a grid over feature centres for the landmark zone queries.
#pragma once

#include "gl/Objects.h"

#include <loamap/pack/Manifest.h>

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace loamap {

/** Texels of the feature texture: three RGBA32F texels per id (layout in chunks/feature.glsl),
 *  `rows` rows of LOAMAP_FEATURE_TEX_WIDTH texels. */
struct FeatureTexels {
    std::vector<float> rgba;
    int rows = 1;
};
FeatureTexels featureTexels(const pack::Manifest &manifest);

/** What the vertex stage weighs a feature by. */
struct FeatureSpan {
    pack::FeatureKind kind = pack::FeatureKind::Block;
    std::uint8_t loa = 0, lastLoa = 0, flags = 0;
};

class FeatureTable {
  public:
    explicit FeatureTable(const pack::Manifest &manifest);

    /** One past the largest feature id. */
    std::uint32_t idCount() const noexcept { return std::uint32_t(mCentre.size()); }
    glm::vec2 centre(std::uint32_t id) const { return mCentre[id]; }
    std::uint8_t kind(std::uint32_t id) const { return mKind[id]; }
    const std::array<float, 4> &bounds(std::uint32_t id) const { return mBounds[id]; }
    /** Kind, LOA span and flags: what the vertex stage weighs the feature by. */
    const FeatureSpan &span(std::uint32_t id) const { return mSpan[id]; }
    /** Ground height under the feature (m; 0 without terrain). */
    float ground(std::uint32_t id) const { return mGround[id]; }
    /** Its top: the ground under it plus its height (m). */
    float top(std::uint32_t id) const { return mTop[id]; }
    /** The feature it generalizes to (its block), or kNoParent. */
    static constexpr std::uint32_t kNoParent = ~0u;
    std::uint32_t parent(std::uint32_t id) const { return mParent[id]; }

    /** Calls `fn(id)` for every squeezable feature (building, wood, block) whose centre lies in
     *  a grid cell that meets the square of half-size `radiusM` about `c` (a superset of the
     *  features whose centre is within `radiusM`). */
    template <typename Fn> void forEachNear(glm::vec2 c, float radiusM, Fn &&fn) const {
        const int gx0 = cellX(c.x - radiusM) - 1, gx1 = cellX(c.x + radiusM) + 1;
        const int gy0 = cellY(c.y - radiusM) - 1, gy1 = cellY(c.y + radiusM) + 1;
        for (int gy = std::max(gy0, 0); gy <= std::min(gy1, mGridH - 1); ++gy)
            for (int gx = std::max(gx0, 0); gx <= std::min(gx1, mGridW - 1); ++gx)
                for (std::uint32_t id :
                     mGrid[std::size_t(gy) * std::size_t(mGridW) + std::size_t(gx)])
                    fn(id);
    }

    /** The feature texture (render thread). */
    const gl::Texture &texture() const noexcept { return mTexture; }
    void upload(const pack::Manifest &manifest);
    /** Forgets the texture (inside a gl::ContextLostScope); upload makes it again. */
    void forgetGl() { mTexture = gl::Texture(gl::NoCreate); }

  private:
    int cellX(float x) const;
    int cellY(float y) const;

    std::vector<glm::vec2> mCentre;
    std::vector<std::uint8_t> mKind;
    std::vector<std::array<float, 4>> mBounds;
    std::vector<FeatureSpan> mSpan;
    std::vector<float> mGround, mTop;
    std::vector<std::uint32_t> mParent;
    float mGridX0 = 0, mGridY0 = 0, mGridCell = 50.0f;
    int mGridW = 1, mGridH = 1;
    std::vector<std::vector<std::uint32_t>> mGrid;
    gl::Texture mTexture{gl::NoCreate};
};

} // namespace loamap
