// SPDX-License-Identifier: MIT
// The LABL and GLYP sections (layouts in Format.h): labels shaped offline and the signed-
// distance glyph atlas they use, as varints in the compressed manifest.
#pragma once

#include <loamap/Result.h>
#include <loamap/pack/Manifest.h>

#include <span>
#include <vector>

namespace loamap::pack {

std::vector<std::uint8_t> encodeLabels(const std::vector<Label> &labels);
std::vector<std::uint8_t> encodeGlyphAtlas(const GlyphAtlas &atlas);

/** Decodes `count` labels; every glyph index must be below `glyphCount`, every road a street
 *  is made of in `network` (which makes its points). */
Result<std::vector<Label>> decodeLabels(std::span<const std::uint8_t> payload, std::uint32_t count,
                                        std::size_t glyphCount, const RoadNetwork &network);
/** Decodes an atlas of `count` glyphs: every rectangle inside it, its pixels all there. */
Result<GlyphAtlas> decodeGlyphAtlas(std::span<const std::uint8_t> payload, std::uint32_t count);

} // namespace loamap::pack
