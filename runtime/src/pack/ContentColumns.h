// SPDX-License-Identifier: MIT
// The POIS and ATTR sections (layouts in Format.h): points of interest over their name labels,
// and the sources' attribution notices, as varints in the compressed manifest.
#pragma once

#include <loamap/Result.h>
#include <loamap/pack/Manifest.h>

#include <span>
#include <string>
#include <vector>

namespace loamap::pack {

std::vector<std::uint8_t> encodePois(const std::vector<Poi> &pois);
std::vector<std::uint8_t> encodeAttribution(const std::vector<Notice> &notices);

/** Decodes `count` POIs: labels ascending, each a Poi label of `labels`, icon glyphs below
 *  `glyphCount`, categories known. */
Result<std::vector<Poi>> decodePois(std::span<const std::uint8_t> payload, std::uint32_t count,
                                    const std::vector<Label> &labels, std::size_t glyphCount);
Result<std::vector<Notice>> decodeAttribution(std::span<const std::uint8_t> payload,
                                              std::uint32_t count);

} // namespace loamap::pack
