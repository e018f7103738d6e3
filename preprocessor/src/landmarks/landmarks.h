// SPDX-License-Identifier: MIT
// Landmarks (thesis 4.2-4.3): detection within cells and the Delaunay voting hierarchy.
#pragma once

#include "model/model.h"

#include <optional>
#include <string>
#include <vector>

namespace loamap::prep {

/** How far a skyline peak looks around it, in typical LOA1 cells (the cell's side, the median
 *  over the buildings): its cell and the cells next to it. */
inline constexpr double kProminenceCells = 2.0;
/** A skyline peak is this much taller than the next tallest building around it (a tower of
 *  87 m over one of 72 m: 1.21)... */
inline constexpr double kSkylineStep = 1.15;
/** ...and at least this many times the city's median building height (as drawn), so that a
 *  house a storey above its street is not a peak. */
inline constexpr double kSkylineFloor = 2.0;

/** The radius a skyline peak is judged in: kProminenceCells typical LOA1 cells (0 without
 *  cells). */
double prominenceRadiusM(const SourceData &data, const std::vector<Polygon> &cells,
                         const std::vector<std::optional<std::uint32_t>> &cellOf);

/** The skyline's peaks: each building with a height of its own (not defaulted), at least
 *  kSkylineFloor times the median height, that stands kSkylineStep times above every other
 *  building (as drawn, defaulted or not) within `radiusM` of its centroid. The thesis' cell
 *  test misses the tallest tower of a district of towers, whose cell's spread is wide; this
 *  test does not. */
std::vector<bool> skylinePeaks(const std::vector<Building> &buildings, double radiusM);

/** Local landmarks (height outliers within their LOA1 cell), the skyline's peaks
 *  (skylinePeaks) and tagged ones, in building order. Reads every building's record (a split:
 *  rank 0 only). */
std::vector<LandmarkInfo> detectLandmarks(const SourceData &data, const std::vector<Polygon> &cells,
                                          const std::vector<std::optional<std::uint32_t>> &cellOf,
                                          const Settings &settings);

/** Delaunay voting hierarchy over the landmarks' records; fills level, weight class and
 *  visibility interval. A CGAL failure stops the hierarchy at the level reached (every
 *  landmark keeps a valid level and interval) and writes a message to `warning` when given. */
void buildLandmarkHierarchy(std::vector<LandmarkInfo> &landmarks, const Settings &settings,
                            std::string *warning = nullptr);

/** A landmark's radius: its footprint's farthest vertex from the centroid (0 where this rank
 *  does not hold the footprint). */
double landmarkRadiusM(const Building &building);

/** d_end per weight class (thesis Table 4.1): 2, 5, 10, 30, 100 km, infinity. */
double visibilityEndM(int weightClass);

} // namespace loamap::prep
