// SPDX-License-Identifier: MIT
// Landmarks (thesis 4.2-4.3): detection within cells and the Delaunay voting hierarchy.
#pragma once

#include "model/model.h"

#include <optional>
#include <string>
#include <vector>

namespace loamap::prep {

/** Local landmarks (height outliers within their LOA1 cell) plus tagged ones, in building
 *  order. Reads every building's record (a split: rank 0 only). */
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
