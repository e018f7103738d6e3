// SPDX-License-Identifier: MIT
#include "OptionsCheck.h"

#include "gl/Interface.h"

#include <cmath>
#include <string>

namespace loamap {

namespace {

Result<void> invalid(const std::string &what) { return fail(ErrorCode::InvalidArgument, what); }

} // namespace

Result<void> validateOptions(const MapOptions &o, std::size_t n, std::size_t landmarkCount) {
    const LoaOptions &loa = o.loa;
    if (!loa.rangeOverrides.empty()) {
        if (loa.rangeOverrides.size() != n)
            return invalid("LOA range overrides: " + std::to_string(n) + " ranges needed");
        for (const auto &r : loa.rangeOverrides)
            if (!(r[0] <= r[1] && r[1] <= r[2] && r[2] <= r[3]))
                return invalid("LOA range overrides must be ordered d_start <= ... <= d_end");
    }
    if (loa.focusEnu && !(std::isfinite(loa.focusEnu->x) && std::isfinite(loa.focusEnu->y) &&
                          std::isfinite(loa.focusEnu->z)))
        return invalid("LOA options: the focus point must be finite");
    const RouteOverlayOptions &r = o.route;
    if (!(r.widthPx > 0.0f && r.widthPx < 256.0f) || !(r.minWidthM >= 0.0f) ||
        !(r.hiddenAlpha >= 0.0f && r.hiddenAlpha <= 1.0f) || !std::isfinite(r.liftM) ||
        !(r.corridorHalfWidthM > 0.0) || !(r.destinationRadiusM > 0.0) ||
        !(r.corridorSoftM >= 0.0) || r.corridorLoa >= n)
        return invalid("route options: width 0..256 px, minimum width >= 0 m, hidden alpha 0..1, "
                       "corridor half-width and destination radius > 0 m, soft edge >= 0 m, "
                       "corridor LOA in the pack");
    const LabelOptions &lb = o.labels;
    if (!(lb.sizePx >= 4.0f && lb.sizePx <= 128.0f) ||
        !(lb.devicePixelRatio >= 0.25f && lb.devicePixelRatio <= 8.0f) ||
        !(lb.haloPx >= 0.0f && lb.haloPx <= 16.0f) || !(lb.fadeSeconds >= 0.0f) ||
        !(lb.repeatPx >= 50.0f) || !(lb.maxTurnDeg > 0.0f && lb.maxTurnDeg <= 180.0f) ||
        !(lb.gridPx >= 4.0f) || !(lb.paddingPx >= 0.0f) ||
        !(lb.iconSizePx >= 4.0f && lb.iconSizePx <= 128.0f) || !(lb.poiServedPx >= 0.0f) ||
        !(lb.poiSpacingPx >= 1.0f))
        return invalid("label options: size 4..128 px, pixel ratio 0.25..8, halo 0..16 px, "
                       "fade >= 0 s, repeat >= 50 px, turn 0..180 deg, grid >= 4 px, "
                       "padding >= 0 px, icon size 4..128 px, POI served >= 0 px, POI spacing "
                       ">= 1 px");
    const StreamingOptions &s = o.streaming;
    if (s.decodeThreads < 1 || s.decodeThreads > 64 || s.maxUploadsPerFrame < 1)
        return invalid("streaming options: decode threads 1..64, uploads per frame >= 1");
    const ViewOptions &v = o.view;
    if ((v.focusDistanceM && !(*v.focusDistanceM >= 0.0)) ||
        (v.bendRadiusM && !(*v.bendRadiusM > 1.0)) ||
        (v.bendAngleDeg && !(*v.bendAngleDeg >= 0.0 && *v.bendAngleDeg <= 180.0)) ||
        !(v.transitionSeconds >= 0.0))
        return invalid(
            "view options: focus distance >= 0, bend radius > 1 m, bend angle 0..180 deg, "
            "transition >= 0 s");
    const TerrainOptions &t = o.terrain;
    if (t.levels < 1 || t.levels > 10000)
        return invalid("terrain options: levels must be 1..10000");
    if (t.stepM && !(*t.stepM > 0.01)) return invalid("terrain options: step must be > 0.01 m");
    if (!(t.gamma >= 0.0 && t.gamma <= 1.0)) return invalid("terrain options: gamma must be 0..1");
    if (!(t.gammaFarM > t.gammaNearM))
        return invalid("terrain options: gamma far must exceed gamma near");
    if (!(t.lensRadiusM >= 0.0) || !(t.lensSoftnessM >= 0.0))
        return invalid("terrain options: lens radius and softness must be >= 0");
    if (!(t.pixelError > 0.1)) return invalid("terrain options: pixel error must be > 0.1 px");
    if (t.indexEvery < 0) return invalid("terrain options: index contour spacing must be >= 0");
    const LandmarkOptions &l = o.landmarks;
    if (l.maxLandmarks < 0 || l.maxLandmarks > LOAMAP_MAX_LANDMARKS)
        return invalid("landmark options: max landmarks must be 0.." +
                       std::to_string(LOAMAP_MAX_LANDMARKS));
    if (!(l.zeta > 1.0f) || !(l.epsilonFraction >= 0.0f && l.epsilonFraction <= 0.5f) ||
        !(l.breathing >= 0.0f && l.breathing < 1.0f) ||
        (l.dStartOverrideM && !(*l.dStartOverrideM > 0.0f)) || !(l.maxScale >= 1.0f) ||
        !(l.maxOffsetStep > 0.0f))
        return invalid("landmark options: zeta > 1, epsilon 0..0.5, breathing 0..1, d_start > 0, "
                       "max scale >= 1, offset step > 0");
    if (!(l.routeTurnBoostM >= 0.0f))
        return invalid("landmark options: route boost must be >= 0 m");
    for (const LandmarkOverride &ov : l.overrides) {
        if (ov.landmark >= landmarkCount)
            return invalid("landmark override: no landmark " + std::to_string(ov.landmark) +
                           " (the pack has " + std::to_string(landmarkCount) + ")");
        if ((ov.weight && !std::isfinite(*ov.weight)) || (ov.dStartM && !(*ov.dStartM > 0.0f)) ||
            (ov.dEndM && !(*ov.dEndM > (ov.dStartM ? *ov.dStartM : 0.0f))))
            return invalid("landmark override " + std::to_string(ov.landmark) +
                           ": finite weight, d_start > 0, d_end > d_start");
    }
    if (!(o.style.ambient >= 0.0f && o.style.ambient <= 1.0f) || !(o.style.heightTopM > 0.0f) ||
        !(glm::length(o.style.towardsLightEnu) > 0.0f) ||
        !(o.style.roadMinWidthPx >= 0.0f && o.style.roadMinWidthPx <= 16.0f) ||
        !(o.style.fogDistanceFactor >= 0.0f) ||
        !(o.style.outlineShade >= 0.0f && o.style.outlineShade <= 4.0f) ||
        !(o.style.shadowStrength >= 0.0f && o.style.shadowStrength <= 1.0f) ||
        !(o.style.contactStrength >= 0.0f && o.style.contactStrength <= 1.0f))
        return invalid("style: ambient 0..1, height ramp top > 0 m, a non-zero light direction, "
                       "road minimum width 0..16 px, fog distance >= 0, outline shade 0..4, "
                       "shadow and contact strength 0..1");
    return {};
}

} // namespace loamap
