// SPDX-License-Identifier: MIT
// The CPU twin of the per-feature lens weights in chunks/loa_transition.glsl (lensFeatureAlpha)
// for one frame, so each city pass still draws only the ranges of the features it shows when
// lenses are on (scene/FeatureRanges.h). A feature whose decision lies within the slack of a
// lens edge (half floats and texture filtering differ from doubles by that much) is reported
// as ambiguous and drawn in both passes; the vertex stage decides it exactly. Pure (no GL).
#pragma once

#include "lens/LensStack.h"
#include "scene/FeatureTable.h"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace loamap {

class LensWeights {
  public:
    LensWeights(std::vector<LensStack::Placed> lenses, const FeatureTable &features);
    bool empty() const noexcept { return mLenses.empty(); }

    /** The alpha the vertex stage gives feature `id` whose distance alone gives `alphaDist`
     *  at a distance where `dominantLoa` dominates. */
    float alpha(std::uint32_t id, float alphaDist, std::uint32_t dominantLoa, bool &ambiguous);

    /** `id`'s ancestor at LOA `level` along generalizes-to (itself when it is at or above
     *  `level` or has none): the twin of ancestorBox(). */
    std::uint32_t ancestor(std::uint32_t id, std::uint32_t level) const;
    /** A feature's footprint box: centre x, y, half sizes. */
    glm::vec4 box(std::uint32_t id) const;
    /** Lens `i`'s weight for a box (lensBoxWeight) or a point (lensWeight). */
    float boxWeight(std::size_t i, const glm::vec4 &box, bool &ambiguous) const;
    float pointWeight(std::size_t i, glm::vec2 p, bool &ambiguous) const;

  private:
    float weightFromGap(std::size_t i, double gapM, double scaleM, bool &ambiguous) const;

    std::vector<LensStack::Placed> mLenses;
    const FeatureTable &mFeatures;
    struct Cached {
        float weight;
        bool ambiguous;
    };
    std::unordered_map<std::uint64_t, Cached> mBoxCache; // (lens, ancestor) -> weight
};

} // namespace loamap
