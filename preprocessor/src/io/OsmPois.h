// SPDX-License-Identifier: MIT
// Which OSM tags make a point of interest, of which category and how prominent it is (the
// table in docs/map-content.md is this file's twin).
#pragma once

#include "model/model.h"

#include <loamap/pack/Pois.h>

#include <osmium/osm/tag.hpp>
#include <osmium/osm/way.hpp>

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace loamap::prep {

struct PoiTagging {
    pack::PoiCategory category = pack::PoiCategory::Shop;
    std::uint8_t rank = 0; ///< 0..255: the category's base, raised by wikidata / wikipedia
};

/** The POI a tagged element is, or nothing (untagged, or tags no category takes). The first
 *  rule of the table that matches wins, so `amenity=pharmacy` + `shop=chemist` is a pharmacy. */
std::optional<PoiTagging> poiOf(const osmium::TagList &tags);

/** The mean of a small closed way's nodes (lon/lat; under about 500 m a side), where a POI
 *  mapped as an area stands; nothing for open or larger ways. */
std::optional<glm::dvec2> smallAreaCentre(const osmium::Way &way);

/** Whether a node is a point landmark (thesis 3.9.1): a monument, memorial, obelisk, tower,
 *  lighthouse or statue with a name, drawn as a small prism `heightM` tall. */
std::optional<double> pointLandmarkHeightM(const osmium::TagList &tags);

class LocalFrame;

/** Adds each point landmark (a Building prototype whose areaM2 holds the prism's radius, at
 *  lon/lat) to `out` as an octagonal footprint, unless it lies outside the bbox or the map's
 *  extent (`out.boundsM`) or inside a building already read. */
void addPointLandmarks(const std::vector<std::pair<Building, glm::dvec2>> &points,
                       const LocalFrame &frame, const Settings &settings, SourceData &out);

} // namespace loamap::prep
