// SPDX-License-Identifier: MIT
#include "SnapAnimation.h"

#include <algorithm>

namespace loamap::loa {

namespace {
float ease(float t) { return t * t * (3.0f - 2.0f * t); } // smoothstep: no jump at either end
} // namespace

float SnapAnimation::advance(const glm::dvec3 &eye, double distanceM, double timeS,
                             const LoaOptions &o) {
    const double dt = mLastEye ? std::max(0.0, timeS - mLastTimeS) : 0.0;
    const bool still =
        mLastEye && glm::distance(eye, *mLastEye) < o.restSpeedFraction * std::max(distanceM, 1.0);
    if (!still)
        mRestSinceS.reset();
    else if (!mRestSinceS)
        mRestSinceS = mLastTimeS; // still since the previous frame
    const bool resting = mRestSinceS && timeS - *mRestSinceS >= o.restSeconds;
    const float step = o.snapSeconds > 0.0f ? float(dt) / o.snapSeconds : 1.0f;
    mProgress = std::clamp(mProgress + (resting ? step : -2.0f * step), 0.0f, 1.0f);
    mLastEye = eye;
    mLastTimeS = timeS;
    return amount();
}

float SnapAnimation::amount() const noexcept { return ease(mProgress); }

} // namespace loamap::loa
