// SPDX-License-Identifier: MIT
// Douglas-Peucker simplification of a prism tile's rings and road lines, for the coarser
// versions of a tile that far views draw (PrismDecoder.cpp), and of the network's centrelines
// (route/RoadLinesPass). Pure.
#pragma once

#include <loamap/pack/EarClip.h>

#include <glm/glm.hpp>

#include <span>
#include <vector>

namespace loamap {

/** The closed ring's vertices that Douglas-Peucker keeps within `tolerance` (the ring's units):
 *  the first, the one furthest from it, and between two kept ones the furthest beyond the
 *  tolerance from their chord. In their order; empty when fewer than three are left. */
std::vector<pack::IntPoint> simplifyRing(std::span<const pack::IntPoint> ring, double tolerance);

/** The open line's points that Douglas-Peucker keeps within `tolerance`: both ends, and between
 *  two kept ones the furthest beyond the tolerance from their chord. */
std::vector<glm::vec2> simplifyLine(std::span<const glm::vec2> line, float tolerance);

/** The same in space (the distance from the chord in 3D), for lines with heights. */
std::vector<glm::dvec3> simplifyLine(std::span<const glm::dvec3> line, double tolerance);

} // namespace loamap
