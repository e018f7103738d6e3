// SPDX-License-Identifier: MIT
#include "ViewAnimation.h"

#include <glm/glm.hpp>

namespace loamap {

Bend targetBend(const Camera &camera, const ViewOptions &v,
                const std::optional<std::array<double, 4>> &dataBoundsM) {
    Bend b = bendFor(camera, v.mode, dataBoundsM);
    if (v.mode != ViewMode::Perspective) {
        if (v.focusDistanceM) b.s0M = *v.focusDistanceM;
        if (v.bendRadiusM) b.radiusM = *v.bendRadiusM;
        if (v.bendAngleDeg) b.angleRad = glm::radians(*v.bendAngleDeg);
    }
    return b;
}

void ViewAnimation::start(const Bend &from, double timeS) {
    mFrom = from;
    mStartS = timeS;
    mStarted = true;
}

bool ViewAnimation::running(double timeS, double seconds) const {
    return mStarted && seconds > 0.0 && timeS - mStartS < seconds;
}

Bend ViewAnimation::bendAt(const Bend &target, double timeS, double seconds) const {
    if (!running(timeS, seconds)) return target;
    const double t = std::max(0.0, (timeS - mStartS) / seconds);
    const double smooth = t * t * (3.0 - 2.0 * t);
    return mixBends(mFrom, target, smooth);
}

} // namespace loamap
