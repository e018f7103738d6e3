// SPDX-License-Identifier: MIT
#include "RouteOverlay.h"

#include "route/RouteGeometry.h"

#include <algorithm>

namespace loamap {

float choremeWeight(const std::vector<pack::LoaInfo> &loas, const RouteOverlayOptions &o,
                    double distanceM) {
    if (!o.choremes || loas.size() < 2) return 0.0f;
    const double start = std::max(1.0, double(loas[1].rangeM[1]));
    const double t = std::clamp((distanceM - start) / start, 0.0, 1.0);
    return float(t * t * (3.0 - 2.0 * t));
}

Result<void> RouteOverlay::set(const std::vector<glm::dvec2> &pointsM,
                               std::span<const Maneuver> maneuvers,
                               const pack::RoadNetwork &network, const RouteOverlayOptions &o,
                               LensStack &lenses) {
    mPoints = pointsM;
    mTurns = routeTurns(pointsM);
    // A point every 20 m follows the ground and the bend between the route's own points.
    mPass.set(routeOnGround(pointsM, network, 20.0));
    mChoreme = choremeRoute(pointsM, maneuvers);
    mChoremePass.set(routeOnGround(mChoreme.pointsM, network, 20.0));
    if (auto ok = refreshLenses(o, lenses); !ok) {
        clear(lenses);
        return ok;
    }
    return {};
}

void RouteOverlay::clear(LensStack &lenses) {
    mPoints.clear();
    mTurns.clear();
    mPass.clear();
    mChoreme = {};
    mChoremePass.clear();
    (void)refreshLenses({}, lenses); // no points: only removes the lenses
}

void RouteOverlay::forgetLens(LensId id) {
    if (id == mCorridor) mCorridor = 0;
    if (id == mDestination) mDestination = 0;
}

Result<void> RouteOverlay::refreshLenses(const RouteOverlayOptions &o, LensStack &lenses) {
    if (mCorridor) lenses.remove(mCorridor), mCorridor = 0;
    if (mDestination) lenses.remove(mDestination), mDestination = 0;
    if (mPoints.size() < 2 || !o.corridor) return {};
    GeneralizationLens corridor;
    corridor.shape = LensShape::Polyline;
    corridor.pointsM = mPoints;
    corridor.radiusM = o.corridorHalfWidthM;
    corridor.loa = o.corridorLoa;
    corridor.priority = o.corridorPriority;
    corridor.softM = o.corridorSoftM;
    GeneralizationLens destination = corridor;
    destination.shape = LensShape::Circle;
    destination.pointsM.clear();
    destination.centreM = mPoints.back();
    destination.radiusM = o.destinationRadiusM;
    auto a = lenses.add(corridor);
    if (!a) return tl::unexpected(a.error());
    mCorridor = *a;
    auto b = lenses.add(destination);
    if (!b) return tl::unexpected(b.error());
    mDestination = *b;
    return {};
}

} // namespace loamap
