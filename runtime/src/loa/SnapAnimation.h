// SPDX-License-Identifier: MIT
// Snap at rest (thesis 3.9.3): while the camera moves, LOAs cross-fade; once it has
// stayed still (eye moving less than a fraction of the viewing distance per frame) for a
// while, the view eases to the dominant LOA alone, and eases back when the camera moves
// again. Driven by the app's clock only (time passed in), so it is testable and headless
// renders stay deterministic. Pure (no GL).
#pragma once

#include <loamap/MapOptions.h>

#include <glm/glm.hpp>

#include <optional>

namespace loamap::loa {

class SnapAnimation {
  public:
    /** The snap amount for a frame at `timeS` (0: cross-fade, 1: only the dominant LOA), given
     *  the camera eye and its distance to the look-at point. Call once per frame. */
    float advance(const glm::dvec3 &eyeEnu, double distanceM, double timeS,
                  const LoaOptions &options);
    /** The amount of the last frame (picking repeats it). */
    float amount() const noexcept;
    /** At rest: fully snapped, nothing left to animate while the camera stays still. */
    bool settled() const noexcept { return mProgress >= 1.0f; }

  private:
    std::optional<glm::dvec3> mLastEye;
    double mLastTimeS = 0.0;
    std::optional<double> mRestSinceS;
    float mProgress = 0.0f; // linear 0..1, eased on output
};

} // namespace loamap::loa
