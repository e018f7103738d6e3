// SPDX-License-Identifier: MIT
// CityJSON 1.1 / 2.0 input: buildings from their LoD1/LoD2 geometry, roads as cell
// barriers, land use, plant cover and water as areas, in the pack's local frame.
#pragma once

#include "model/model.h"

#include <cstdint>
#include <span>
#include <string>

namespace loamap::prep {

/** A 3D city model's positional accuracy (SourceData::positionAccuracyM): surveyed or
 *  photogrammetric LoD1/LoD2 models place walls to a few decimetres. */
inline constexpr double kModelPositionAccuracyM = 0.25;

/** Reads a CityJSON document from `bytes` (`name` for messages). Settings::crs overrides
 *  metadata.referenceSystem (a file without one is an error naming --crs); Settings::lod picks
 *  the LoD (default: the highest each object has). Broken objects are skipped and counted in
 *  ReadStats; a document that is not CityJSON 1.1/2.0, lacks vertices or transform, or has an
 *  unknown CRS is an error. */
Result<SourceData> readCityJsonBuffer(std::span<const std::uint8_t> bytes, const Settings &settings,
                                      const std::string &name);

} // namespace loamap::prep
