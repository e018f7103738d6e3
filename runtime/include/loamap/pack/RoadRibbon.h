// SPDX-License-Identifier: MIT
// A road's surface made from its centre line, in the decode workers: the pack stores the line
// and a half width instead of the ribbon's outline (about a third of the points). Shared by the
// decoder and the writer, which makes the same triangles for the mesh codecs and counts them.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace loamap::pack {

/** A ribbon's flat geometry: points in the plane and counter-clockwise triangles over them. */
struct RibbonMesh {
    std::vector<glm::vec2> points;
    std::vector<std::uint32_t> indices;
};

/** The arc step of a round join or cap of radius `halfWidthM` whose chords stay within
 *  `toleranceM` of the arc: 2 acos(1 - tolerance / radius), between pi / 64 and pi / 2. */
float ribbonArcStep(float halfWidthM, float toleranceM);

/**
 * Appends the surface of `line` widened by `halfWidthM` each side to `out`: a quad per
 * segment, a round join on the outer side of each turn, and at each end a round cap (`roundStart`,
 * `roundEnd`) or none (an end cut at the pack's extent). Repeated points are skipped; a line of
 * fewer than two distinct points adds nothing. Quads and joins overlap on the inner side of a
 * turn, which an opaque surface does not show.
 */
void roadRibbon(std::span<const glm::vec2> line, float halfWidthM, float toleranceM,
                bool roundStart, bool roundEnd, RibbonMesh &out);

} // namespace loamap::pack
