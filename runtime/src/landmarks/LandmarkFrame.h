// SPDX-License-Identifier: MIT
// Per-frame landmark state (thesis 4.4-4.5): scale factors, the MaxLM most important
// landmarks in view, displacement carried from the last frame with a rate limit. Pure (no GL):
// tested in tests/unit/LandmarkFrameTest.cpp.
#pragma once

#include "gl/UniformBlocks.h"
#include "view/Culling.h"

#include <loamap/Landmarks.h>
#include <loamap/MapOptions.h>
#include <loamap/pack/Manifest.h>

#include <cstdint>
#include <functional>
#include <span>
#include <unordered_map>
#include <vector>

namespace loamap {

class LandmarkFrame {
  public:
    /** Selects and scales the landmarks for a camera at `eyeEnu`. `advance`: a new frame, the
     *  displacement moves on (rate-limited) from last frame's offsets; otherwise (picking) the
     *  offsets of the last frame are used as they are and nothing is remembered. `groundM`:
     *  the ground height under each landmark (empty: 0), which distances are measured to. */
    void evaluate(const std::vector<pack::Landmark> &landmarks, const LandmarkOptions &options,
                  const glm::dvec3 &eyeEnu, const Frustum &frustum, bool advance,
                  std::span<const float> groundM = {},
                  const std::function<void(std::vector<LandmarkState> &)> &confine = {});

    /** Takes `active` as this frame's landmarks as they are (another pack's: chosen with the
     *  first pack's, render/MapPacks.cpp). */
    void assign(std::vector<LandmarkState> active) { mActive = std::move(active); }

    /** The landmarks enhanced this frame (s > 1), most important first. */
    const std::vector<LandmarkState> &active() const noexcept { return mActive; }

    /** This frame's distortion zones for the fragment stage. */
    gl::LandmarkBlock block(const LandmarkOptions &options) const;

  private:
    std::vector<LandmarkState> mActive;
    std::unordered_map<std::uint32_t, glm::vec2> mLastOffsets;
    std::unordered_map<std::uint32_t, glm::vec2> mMeasuredFrom; // the last frame's distances
};

} // namespace loamap
