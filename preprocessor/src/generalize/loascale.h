// SPDX-License-Identifier: MIT
// The LOA scale: where each LOA takes over (from the data or a fixed table), the pixel
// tolerance of each LOA and how long a landmark is stored.
#pragma once

#include "model/model.h"

#include <loamap/pack/Format.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

namespace loamap::prep {

/** The validity range (d_start, d_fullStart, d_fullEnd, d_end) of LOA k: shown fully from
 *  its edge, handing over to the next LOA in the last quarter of its span. */
std::array<float, 4> loaRange(const LoaScale &scale, std::size_t k);

/** The fixed table of earlier packs: LOA k takes over at 600 m x 2.2^(k-1). */
LoaScale fixedLoaScale(std::size_t loaCount);

/** LOA ranges from the data (the thesis: "set automatically"). LOA k hands over to
 *  LOA k+1 at the distance where its typical element shrinks to `loaLegiblePx` on the reference
 *  view (viewHeightPx, fovYDeg): for LOA0 the median building footprint (square root of its
 *  area), for a cell LOA the cell a typical square metre of building lies in (the
 *  building-area-weighted median of the cells' square-root areas). Each LOA is kept over at
 *  least a factor 1.5 of distance. `cellOf[k][b]`: building b's cell at cell LOA k (LOA k+1).
 *  Settings::loaEdgesM, when set, wins. */
LoaScale loaScaleFromData(const SourceData &data, const std::vector<std::vector<Polygon>> &cells,
                          const std::vector<std::vector<std::optional<std::uint32_t>>> &cellOf,
                          const Settings &settings);

using pack::kReachExtents; // how far out a camera goes over a pack, in extents
/** A coarser LOA is worth storing when its typical element is at least this much larger than
 *  the finer LOA's: less and the two look alike. */
inline constexpr double kMinLoaGrowth = 1.25;

/** How many LOAs of `scale` a user can see over a pack with `boundsM`: LOA0 and LOA1, then each
 *  next LOA while its typical element grows by kMinLoaGrowth and it takes over within the
 *  reach (it is fully shown before kReachExtents extents, with a fifth to spare, so it is the
 *  dominant LOA at some distance a camera goes). The LOAs beyond are not stored. A fixed
 *  table (no typical sizes) keeps them all. */
std::size_t reachableLoaCount(const LoaScale &scale, const std::array<double, 4> &boundsM);

/** An LOA's geometry tolerance: one pixel at its d_start, never finer than Clipper's 5 cm
 *  arcs. */
double toleranceOf(const LoaScale &scale, std::size_t loa, const Settings &settings);

/** The last LOA a landmark is stored for: its level + 1, or the first LOA fully shown beyond
 *  d_end plus the widest end blend the runtime allows (half the interval), so the landmark
 *  stays drawn, and scaled, over its whole interval whatever LOA is current;
 *  the last LOA for an endless interval. */
std::uint32_t landmarkLastLoa(const LandmarkInfo &landmark, const LoaScale &scale);

/** Size of one pixel (m) at distance `d` on the reference view (settings' height, field of
 *  view): the tolerance an LOA's geometry is simplified to. */
double pixelSizeM(double distanceM, const Settings &settings);

} // namespace loamap::prep
