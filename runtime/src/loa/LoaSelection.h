// SPDX-License-Identifier: MIT
// LOA selection (thesis 3.9.3): validity ranges, the contribution function (the C++ twin of
// loaContribution() in shaders_es/chunks/loa_transition.glsl), which city tiles a view needs
// and which of them take part in the translucent blend. Pure (no GL).
#pragma once

#include "lens/LensStack.h"
#include "scene/FeatureTable.h"
#include "view/Culling.h"

#include <loamap/MapOptions.h>
#include <loamap/NonLinearView.h>
#include <loamap/pack/Manifest.h>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace loamap::loa {

using Range = std::array<float, 4>; ///< d_start, d_fullStart, d_fullEnd, d_end (metres)

/** 0 outside [d_start, d_end], rising linearly to 1 at d_fullStart, 1 to d_fullEnd, falling
 *  to 0 at d_end. */
float contribution(const Range &range, float distanceM);

/** A feature or tile shared by the LOAs first..last: the sum of their contributions, at most 1
 *  (the twin of spanContribution() in loa_transition.glsl). */
float spanContribution(std::span<const Range> ranges, std::uint32_t first, std::uint32_t last,
                       float distanceM);

/** The LOA with the largest contribution at d, ties to the finer one (twin of dominantLoa()). */
std::uint32_t dominantLoa(std::span<const Range> ranges, float distanceM);

/** The alpha loaTransition() in loa_transition.glsl gives a feature at ground distance d:
 *  its LOA's contribution (buildings, blocks) or its span's, eased by `snap` (0..1) towards 1
 *  for the dominant LOA and 0 for the others; 0 or 1 in the vertical transition, 0 beyond a
 *  neighbouring version of itself. */
float featureAlpha(std::span<const Range> ranges, const FeatureSpan &feature, float distanceM,
                   float snap, TransitionMode transition);

/** The snap of the bent ground at `groundEnu` (twin of bentSnap() in chunks/bend_block.glsl):
 *  0 up to the focus distance, 1 from a quarter of the arc on, so the far city a bend lifts
 *  into view shows one LOA, not two cross-fading. 0 without a bend. */
float bentSnap(const Bend &bend, glm::dvec2 groundEnu);

/** The range in use for `loa`: the override when `options` has them, else the pack's. */
Range rangeOf(const pack::Manifest &manifest, const LoaOptions &options, std::uint32_t loa);

/** Nearest and farthest distance from `eyeEnu` to a tile box (feature distances are measured
 *  to ground centres, which lie inside the box). */
struct TileDistance {
    double nearM, farM;
};
TileDistance tileDistance(const glm::dvec3 &eyeEnu, const std::array<float, 6> &boundsM);

/** A city tile the view needs, with its distance interval. */
struct CityTile {
    std::uint32_t tile;
    double nearM, farM;
};

/** True when the tile's xy bounds meet one of `regions` (any LOA). */
bool tileMeetsRegions(const std::array<float, 6> &tileBoundsM, std::span<const LensRegion> regions);

/** City (non-terrain) tiles in the frustum (bent when the bend is on) whose distance interval
 *  (from `referenceEnu`: the eye, or the focus) meets the range of an LOA of their span, or
 *  that a lens region showing an LOA of their span meets, in tile order. */
std::vector<CityTile> cityTilesInView(const pack::Manifest &manifest, const LoaOptions &options,
                                      const glm::dvec3 &referenceEnu, const Frustum &frustum,
                                      const Bend &bend, std::span<const LensRegion> lenses = {});

/** True when a tile at [nearM, farM] meets the rising or falling blend zone of `range`: only
 *  those tiles can hold translucent fragments in the alpha transition. */
bool meetsBlendZone(const Range &range, double nearM, double farM);
/** The same for a tile shared by `first..last`: the rising zone of the first, the falling zone
 *  of the last (inside the span the contributions sum to 1). */
bool spanMeetsBlendZone(const pack::Manifest &manifest, const LoaOptions &options,
                        std::uint32_t first, std::uint32_t last, double nearM, double farM);

} // namespace loamap::loa
