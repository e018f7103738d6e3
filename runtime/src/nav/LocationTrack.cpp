// SPDX-License-Identifier: MIT
#include "LocationTrack.h"

#include <algorithm>
#include <cmath>

namespace loamap {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEaseS = 0.8;       ///< time constant of the correction towards a new fix
constexpr double kTeleportM = 200.0; ///< a correction this large is a jump, not eased

glm::dvec2 along(double headingDeg) {
    const double r = headingDeg * kPi / 180.0;
    return {std::sin(r), std::cos(r)}; // clockwise from north (+y)
}

} // namespace

glm::dvec2 LocationTrack::predicted(const Fix &f, double timeS) const {
    if (std::isnan(f.headingDeg) || f.speedMps <= 0.0) return f.positionM;
    const double dt = std::clamp(timeS - f.timeS, 0.0, kLocationPredictS);
    return f.positionM + along(f.headingDeg) * (f.speedMps * dt);
}

void LocationTrack::fix(glm::dvec2 positionM, const Location &in) {
    Fix f;
    f.positionM = positionM;
    f.speedMps = std::isfinite(in.speedMps) ? std::max(in.speedMps, 0.0) : 0.0;
    f.accuracyM = std::isfinite(in.accuracyM) ? std::max(in.accuracyM, 0.0) : 0.0;
    f.timeS = in.timeS;
    f.headingDeg = std::isfinite(in.headingDeg) ? std::fmod(in.headingDeg + 360.0, 360.0)
                                                : std::numeric_limits<double>::quiet_NaN();
    if (std::isnan(f.headingDeg) && mLast) { // from the movement, where it is clearly movement
        const glm::dvec2 d = positionM - mLast->positionM;
        if (glm::length(d) > std::max(3.0, 0.5 * f.accuracyM))
            f.headingDeg = std::fmod(std::atan2(d.x, d.y) * 180.0 / kPi + 360.0, 360.0);
    }
    // The shown position stays where it was; the difference to the new prediction eases out.
    if (mLast) {
        const ShownLocation shown = at(in.timeS);
        mOffsetM = shown.positionM - predicted(f, in.timeS);
        if (glm::length(mOffsetM) > kTeleportM) mOffsetM = glm::dvec2(0.0);
    } else {
        mOffsetM = glm::dvec2(0.0);
    }
    mLast = f;
}

ShownLocation LocationTrack::at(double timeS) const {
    ShownLocation s;
    if (!mLast) return s;
    const Fix &f = *mLast;
    s.valid = true;
    s.headingDeg = f.headingDeg;
    s.accuracyM = f.accuracyM;
    s.speedMps = f.speedMps;
    s.stale = timeS - f.timeS > kLocationStaleS;
    const double dt = std::max(0.0, timeS - f.timeS);
    // The offset decays exponentially, but never faster than kLocationEaseMps.
    const double len = glm::length(mOffsetM);
    double left = len * std::exp(-dt / kEaseS);
    left = std::max(left, len - kLocationEaseMps * dt);
    const glm::dvec2 offset = len > 0.0 ? mOffsetM * (left / len) : glm::dvec2(0.0);
    s.positionM = predicted(f, timeS) + offset;
    return s;
}

} // namespace loamap
