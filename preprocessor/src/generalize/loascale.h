// SPDX-License-Identifier: MIT
// Per-LOA abstraction of roads and areas (issue 11): the pixel tolerance of each LOA, the
// versions a road or area keeps across LOAs (stored once per span), clipping to the pack's
// extent, and the spatial order features are numbered in.
#pragma once

#include "model/model.h"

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

/** LOA ranges from the data (issue 12; the thesis: "set automatically"). LOA k hands over to
 *  LOA k+1 at the distance where its typical element shrinks to `loaLegiblePx` on the reference
 *  view (viewHeightPx, fovYDeg): for LOA0 the median building footprint (square root of its
 *  area), for a cell LOA the cell a typical square metre of building lies in (the
 *  building-area-weighted median of the cells' square-root areas). Each LOA is kept over at
 *  least a factor 1.5 of distance. `cellOf[k][b]`: building b's cell at cell LOA k (LOA k+1).
 *  Settings::loaEdgesM, when set, wins. */
LoaScale loaScaleFromData(const SourceData &data, const std::vector<std::vector<Polygon>> &cells,
                          const std::vector<std::vector<std::optional<std::uint32_t>>> &cellOf,
                          const Settings &settings);

/** An LOA's geometry tolerance: one pixel at its d_start, never finer than Clipper's 5 cm
 *  arcs. */
double toleranceOf(const LoaScale &scale, std::size_t loa, const Settings &settings);

/** The last LOA a landmark is stored for: its level + 1, or the first LOA fully shown beyond
 *  d_end plus the widest end blend the runtime allows (half the interval), so the landmark
 *  stays drawn, and scaled, over its whole interval whatever LOA is current (issue 12);
 *  the last LOA for an endless interval. */
std::uint32_t landmarkLastLoa(const LandmarkInfo &landmark, const LoaScale &scale);

/** A coarser LOA gets its own stored version of a road or area only when its simplification
 *  keeps fewer than this share of the current version's vertices; otherwise it shares it. */
inline constexpr double kNewVersionShare = 0.7;
/** Areas smaller than this many pixels (a square of 4 x 4) at an LOA's d_start leave it. */
inline constexpr double kMinAreaPx2 = 16.0;
/** Woods are fuzzy volumes while their 10 m stand is at least this tall on screen at the
 *  LOA's d_start; flat beyond. */
inline constexpr double kFuzzyMinPx = 8.0;
inline constexpr float kWoodHeightM = 10.0f;

/** The geometry of a road or area shared by the LOAs first..last. */
struct Version {
    std::size_t first = 0, last = 0;
    std::vector<Polygon> shape;
    bool fuzzy = false;
};

/** Appends the version of LOA k, or extends the previous one when k is not much simpler. */
void addVersion(std::vector<Version> &versions, std::size_t k, std::vector<Polygon> shape,
                bool fuzzy = false);
/** pack::kFeatureFlagFinerVersion / CoarserVersion of `v` within `all`. */
std::uint8_t versionFlags(const std::vector<Version> &all, const Version &v);

/** `shapes` clipped to the box x0, y0, x1, y1 (cheap when they lie inside). */
std::vector<Polygon> clipToExtent(std::vector<Polygon> shapes, const std::array<double, 4> &box);

/** Morton (Z-order) key of a point in the box: features numbered in this order are near their
 *  id neighbours, so the pack's id, bounds and vertex deltas stay small. */
std::uint64_t mortonKey(glm::dvec2 p, const std::array<double, 4> &box);

/** Indices of `items` in Morton order of `centre(item)`. */
template <typename T, typename Centre>
std::vector<std::size_t> spatialOrder(const std::vector<T> &items, const std::array<double, 4> &box,
                                      Centre centre) {
    std::vector<std::pair<std::uint64_t, std::size_t>> keyed(items.size());
    for (std::size_t i = 0; i < items.size(); ++i)
        keyed[i] = {mortonKey(centre(items[i]), box), i};
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::size_t> order(items.size());
    for (std::size_t i = 0; i < keyed.size(); ++i)
        order[i] = keyed[i].second;
    return order;
}

inline glm::dvec2 boxCentre(const std::array<double, 4> &b) {
    return {0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3])};
}

} // namespace loamap::prep
