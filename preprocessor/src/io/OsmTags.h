// SPDX-License-Identifier: MIT
// How OSM tags map to loamap's classes: road weight and style class (thesis Table 3.1), open
// area classes, landmark tags, and height values with units.
#pragma once

#include "model/model.h"

#include <osmium/osm/tag.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <utility>

namespace loamap::prep {

bool hasTag(const osmium::TagList &t, const char *key, const char *value = nullptr);
/** Water, wood or green for area tags; nothing for other areas. */
std::optional<AreaClass> areaClassOf(const osmium::TagList &t);
/** Road weight and style class, or weight -1 when the way does not bound cells. */
std::pair<int, int> roadClassOf(const osmium::TagList &t);
/** Driving direction of a highway: 1 along the way only, -1 against it, 0 both. `oneway`
 *  wins; without it roundabouts and motorways are one-way along the way. */
int onewayOf(const osmium::TagList &t);
/** Whether a highway is part of a roundabout (`junction=roundabout` or `circular`). */
bool isRoundabout(const osmium::TagList &t);
/** 2: attraction / wikidata, 1: worship, historic, tower, museum..., 0: none. */
int landmarkTagClass(const osmium::TagList &t);
/** The rank of an OSM `place` value (Place::rank). */
std::uint8_t placeRank(std::string_view value);

/** Parses an OSM height value: "12", "12 m", "12.5m", "40'", "40 ft", "10'6\"". */
std::optional<double> parseHeightM(const std::string &text);
/** A building's top and base from `height`, `building:levels` (+ `roof:height`), `min_height`
 *  and `building:min_level`: a value above Settings::maxHeightM is ignored and a base at or
 *  above the top dropped, each counted in `repaired`; no height: Settings::defaultHeightM. */
void buildingHeights(const osmium::TagList &t, const Settings &s, Building &b,
                     std::map<std::string, std::uint64_t> &repaired);

} // namespace loamap::prep
