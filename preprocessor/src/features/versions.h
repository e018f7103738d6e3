// SPDX-License-Identifier: MIT
// The versions of a road or area across LOAs (one stored per span of LOAs that look alike),
// and clipping to the pack's extent.
#pragma once

#include "model/model.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace loamap::prep {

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
    std::vector<CutLine> lines; ///< a road's centre lines (its shape is empty)
    bool fuzzy = false;
};

/** Appends the version of LOA k, or extends the previous one when k is not much simpler. */
void addVersion(std::vector<Version> &versions, std::size_t k, std::vector<Polygon> shape,
                bool fuzzy = false);
/** The same for a road's centre lines, by what they cost to draw: `cost(lines, k)`, the
 *  triangles of their ribbons at LOA k's tolerance (the round joins get coarser as the
 *  tolerance grows, even where the line keeps its points). */
void addVersion(std::vector<Version> &versions, std::size_t k, std::vector<CutLine> lines,
                const std::function<double(const std::vector<CutLine> &, std::size_t)> &cost);
/** pack::kFeatureFlagFinerVersion / CoarserVersion of `v` within `all`. */
std::uint8_t versionFlags(const std::vector<Version> &all, const Version &v);

/** `shapes` clipped to the box x0, y0, x1, y1 (cheap when they lie inside). */
std::vector<Polygon> clipToExtent(std::vector<Polygon> shapes, const std::array<double, 4> &box);

/** `shapes` clipped to what the pack's surfaces cover: SourceData::cutRingM when it is a cut,
 *  else the extent (clipToExtent). */
std::vector<Polygon> clipToSurface(std::vector<Polygon> shapes, const SourceData &data);

} // namespace loamap::prep
