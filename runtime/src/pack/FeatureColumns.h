// SPDX-License-Identifier: MIT
// The FEAT section (layout in Format.h): the feature table as columns of varints,
// which compress well in the manifest (ids, kinds and LOAs repeat; bounds and
// OSM ids are small deltas in the writer's spatial order).
#pragma once

#include <loamap/Result.h>
#include <loamap/pack/Manifest.h>

#include <span>
#include <string>
#include <vector>

namespace loamap::pack {

/** Encodes `features` and appends their names to `strings` (names first in STRS). */
std::vector<std::uint8_t> encodeFeatureColumns(const std::vector<Feature> &features,
                                               std::string &strings);

/** Decodes `count` features; names are read from `strings` in feature order. Checks the
 *  bytes only (PackReader checks ids, LOAs and references). */
Result<std::vector<Feature>> decodeFeatureColumns(std::span<const std::uint8_t> payload,
                                                  std::uint32_t count,
                                                  std::span<const std::uint8_t> strings);

/** The FSRC section's records (Format.h) for the features not from OSM or not extruded;
 *  `count` receives their number (0: leave the section out). */
std::vector<std::uint8_t> encodeFeatureSources(const std::vector<Feature> &features,
                                               std::uint32_t &count);

/** Sets source, LoD and geometry of the features `count` records name (`features` sorted by
 *  id); an id that is not a feature, ids out of order or an unknown source fail. */
Result<void> decodeFeatureSources(std::span<const std::uint8_t> payload, std::uint32_t count,
                                  std::vector<Feature> &features);

} // namespace loamap::pack
