// SPDX-License-Identifier: MIT
#include "RouteTrack.h"

#include <loamap/Planar.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace loamap {

namespace {

/** A fix is matched within this distance along the route of the last match, backwards less
 *  (GPS noise), so that a route passing the same street twice is followed in order. */
constexpr double kAheadM = 400.0, kBehindM = 60.0;

} // namespace

void RouteTrack::setRoute(std::span<const glm::dvec2> pointsM, std::vector<Maneuver> maneuvers) {
    mPoints.assign(pointsM.begin(), pointsM.end());
    mAlong.assign(mPoints.size(), 0.0);
    for (std::size_t i = 1; i < mPoints.size(); ++i)
        mAlong[i] = mAlong[i - 1] + glm::distance(mPoints[i - 1], mPoints[i]);
    mManeuvers = std::move(maneuvers);
    mManeuverAt.clear();
    for (const Maneuver &m : mManeuvers)
        mManeuverAt.push_back(m.point < mAlong.size() ? mAlong[m.point] : 0.0);
    restart();
}

void RouteTrack::clear() {
    mPoints.clear(), mAlong.clear(), mManeuvers.clear(), mManeuverAt.clear();
    mProgress = {};
}

void RouteTrack::restart() { mProgress = {}; }

void RouteTrack::fix(glm::dvec2 p, double accuracyM) {
    if (mPoints.size() < 2) return;
    const bool first = !mProgress.valid;
    double best = std::numeric_limits<double>::infinity(), bestAlong = 0.0;
    glm::dvec2 bestPoint = mPoints.front();
    const auto search = [&](double from, double to) {
        for (std::size_t i = 0; i + 1 < mPoints.size(); ++i) {
            if (mAlong[i + 1] < from || mAlong[i] > to) continue;
            const planar::SegmentPoint q = planar::nearestOnSegment(p, mPoints[i], mPoints[i + 1]);
            if (q.distance < best)
                best = q.distance, bestPoint = q.point,
                bestAlong = mAlong[i] + q.t * (mAlong[i + 1] - mAlong[i]);
        }
    };
    const double tolerance = std::max(kRouteToleranceM, 2.0 * std::max(accuracyM, 0.0));
    if (first) {
        search(0.0, mAlong.back());
    } else {
        search(mProgress.travelledM - kBehindM, mProgress.travelledM + kAheadM);
        // After a gap in the fixes (a tunnel, the app asleep): anywhere further on.
        if (best > tolerance) search(mProgress.travelledM - kBehindM, mAlong.back());
    }
    mProgress.valid = true;
    if (best > tolerance) {
        ++mProgress.fixesOff;
        mProgress.offRoute = mProgress.fixesOff >= kOffRouteFixes;
        if (!first) return; // progress stays where it was
    } else {
        mProgress.fixesOff = 0;
        mProgress.offRoute = false;
    }
    mProgress.travelledM = bestAlong;
    mProgress.matchedM = bestPoint;
}

glm::dvec2 RouteTrack::pointAt(double along) const {
    if (along <= 0.0) return mPoints.front();
    if (along >= mAlong.back()) return mPoints.back();
    const std::size_t i =
        std::size_t(std::upper_bound(mAlong.begin(), mAlong.end(), along) - mAlong.begin());
    const double len = mAlong[i] - mAlong[i - 1];
    return len > 0.0
               ? mPoints[i - 1] + (mPoints[i] - mPoints[i - 1]) * ((along - mAlong[i - 1]) / len)
               : mPoints[i];
}

RouteProgress RouteTrack::progress() const {
    RouteProgress p = mProgress;
    if (!p.valid || mAlong.empty()) return p;
    p.remainingM = std::max(0.0, mAlong.back() - p.travelledM);
    const glm::dvec2 d = pointAt(p.travelledM + 30.0) - pointAt(p.travelledM);
    if (glm::dot(d, d) > 0.0)
        p.bearingDeg =
            std::fmod(std::atan2(d.x, d.y) * 180.0 / 3.14159265358979323846 + 360.0, 360.0);
    p.nextManeuver = -1;
    for (std::size_t k = 0; k < mManeuverAt.size(); ++k)
        if (mManeuvers[k].type != ManeuverType::Depart && mManeuverAt[k] > p.travelledM + 1.0) {
            p.nextManeuver = int(k);
            p.toNextM = mManeuverAt[k] - p.travelledM;
            break;
        }
    return p;
}

} // namespace loamap
