// SPDX-License-Identifier: MIT
#pragma once

#include "model/model.h"

namespace loamap::bench {

/** Moves every ring of `polygon` by `offset`. */
void shiftPolygon(prep::Polygon &polygon, glm::dvec2 offset);

/** The city cut into about `islands` pieces (a grid over its extent), each piece set on an
 *  island of its own (a coastline ring 150 m around it) at a deterministic place in an area of
 *  `extentKm` x extentKm / 3: clusters of buildings far apart, as an archipelago extract. */
prep::SourceData archipelago(const prep::SourceData &city, int islands, double extentKm);

/** loamap-bench --pack-only INPUT --archipelago N: pack time per building of the city and of its
 *  archipelago of about N islands over 30, 100, 300 and 1,000 km, in one run; one JSON line
 *  each, with the islands' share of the area. */
int runArchipelagoBench(const prep::SourceData &city, int islands);

} // namespace loamap::bench
