// SPDX-License-Identifier: MIT
// The only door to CGAL: functions in loamap/GLM types. CGAL templates compile slowly and
// stay inside src/cgal/*.cpp (an OBJECT library).
#pragma once

#include "../model.h"

#include <array>
#include <cstdint>
#include <vector>

namespace loamap::prep::cgal {

/** Delaunay neighbours of each point (CGAL Delaunay_triangulation_2). Duplicate points share
 *  the neighbours of the first copy. */
std::vector<std::vector<std::uint32_t>> delaunayNeighbours(const std::vector<glm::dvec2>& points);

/**
 * The bounded faces of the 2D arrangement (CGAL Arrangement_2, exact constructions) of the
 * polylines `lines` and the rectangle `boxM` (x0, y0, x1, y1): outer rings counter-clockwise,
 * holes clockwise. Dead-end segments inside a face (antennas) stay in its ring as zero-area
 * spikes; the buffer subtraction that follows removes them. Faces outside the box are dropped.
 */
std::vector<Polygon> arrangementFaces(const std::vector<std::vector<glm::dvec2>>& lines, const std::array<double, 4>& boxM);

/** Triangulates a polygon with holes (constrained Delaunay, faces inside by nesting parity).
 *  Returns counter-clockwise triangles as vertex triples. */
std::vector<std::array<glm::dvec2, 3>> triangulate(const Polygon& polygon);

} // namespace loamap::prep::cgal
