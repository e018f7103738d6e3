// SPDX-License-Identifier: MIT
// Which OSM tags make a point of interest, of which category and how prominent it is (the
// table in docs/map-content.md is this file's twin).
#pragma once

#include <loamap/pack/Pois.h>

#include <osmium/osm/tag.hpp>

#include <cstdint>
#include <optional>

namespace loamap::prep {

struct PoiTagging {
    pack::PoiCategory category = pack::PoiCategory::Shop;
    std::uint8_t rank = 0; ///< 0..255: the category's base, raised by wikidata / wikipedia
};

/** The POI a tagged element is, or nothing (untagged, or tags no category takes). The first
 *  rule of the table that matches wins, so `amenity=pharmacy` + `shop=chemist` is a pharmacy. */
std::optional<PoiTagging> poiOf(const osmium::TagList &tags);

/** Whether a node is a point landmark (thesis 3.9.1): a monument, memorial, obelisk, tower,
 *  lighthouse or statue with a name, drawn as a small prism `heightM` tall. */
std::optional<double> pointLandmarkHeightM(const osmium::TagList &tags);

} // namespace loamap::prep
