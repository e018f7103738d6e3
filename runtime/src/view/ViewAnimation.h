// SPDX-License-Identifier: MIT
// The animated switch between view modes: from the bend in effect when the mode changed to
// the target mode's bend, over `seconds` with a smoothstep. Time is passed in (seconds on any
// monotonic clock): no wall clock here, so tests drive it. Pure (no GL).
#pragma once

#include <loamap/Camera.h>
#include <loamap/MapOptions.h>
#include <loamap/NonLinearView.h>

namespace loamap {

/** The bend a view mode asks for from `camera` over the data's box (bendFor), with the
 *  options' overrides applied. */
Bend targetBend(const Camera &camera, const ViewOptions &view,
                const std::optional<std::array<double, 4>> &dataBoundsM = std::nullopt);

class ViewAnimation {
  public:
    /** Starts a switch at `timeS` from `from` (the bend shown at that moment). */
    void start(const Bend &from, double timeS);
    /** The bend to draw at `timeS` for `target`; the target once `seconds` have passed. */
    Bend bendAt(const Bend &target, double timeS, double seconds) const;
    bool running(double timeS, double seconds) const;

  private:
    Bend mFrom;
    double mStartS = 0.0;
    bool mStarted = false;
};

} // namespace loamap
