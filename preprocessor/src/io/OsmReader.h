// SPDX-License-Identifier: MIT
// The OSM reader (libosmium): buildings, roads, areas and places into SourceData.
#pragma once

#include "model/model.h"

#include <cstdint>
#include <span>
#include <string>

namespace loamap::prep {

/** OSM's positional accuracy (SourceData::positionAccuracyM): footprints and lines traced from
 *  aerial imagery, which places them to about a metre. */
inline constexpr double kOsmPositionAccuracyM = 1.0;

/** Reads buildings, roads and areas from an OSM PBF/XML file (libosmium); `format` is libosmium's
 * ("pbf", "xml", or "" to go by the file name). */
Result<SourceData> readOsm(const std::string &path, const Settings &settings,
                           const std::string &format = "");
/** The same reader over bytes in memory (`format` "pbf" or "xml"; `name` for messages): the
 *  code path loamap-pack uses, for the fuzz target. */
Result<SourceData> readOsmBuffer(std::span<const std::uint8_t> bytes, const std::string &format,
                                 const Settings &settings, const std::string &name);

} // namespace loamap::prep
