// SPDX-License-Identifier: MIT
// The only door to CGAL: functions in loamap/GLM types. CGAL templates compile slowly and
// stay inside src/cgal/*.cpp (an OBJECT library).
#pragma once

#include "model/model.h"

#include <loamap/Result.h>

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace loamap::prep::cgal {

// Every function catches what CGAL throws (precondition failures, assertion failures, memory)
// and returns an Internal error whose message starts with `what` (the cell, LOA or feature the
// caller works on), so one bad input never terminates the process.

/** Delaunay neighbours of each point (CGAL Delaunay_triangulation_2). Duplicate points share
 *  the neighbours of the first copy. */
Result<std::vector<std::vector<std::uint32_t>>>
delaunayNeighbours(const std::vector<glm::dvec2> &points, std::string_view what);

/**
 * The bounded faces of the 2D arrangement (CGAL Arrangement_2, exact constructions) of the
 * polylines `lines` and the rectangle `boxM` (x0, y0, x1, y1): outer rings counter-clockwise,
 * holes clockwise. Dead-end segments inside a face (antennas) stay in its ring as zero-area
 * spikes; the buffer subtraction that follows removes them. Faces outside the box are dropped.
 */
Result<std::vector<Polygon>> arrangementFaces(const std::vector<std::vector<glm::dvec2>> &lines,
                                              const std::array<double, 4> &boxM,
                                              std::string_view what);

/** Triangulates a polygon with holes (constrained Delaunay, faces inside by nesting parity).
 *  Returns counter-clockwise triangles as vertex triples. */
Result<std::vector<std::array<glm::dvec2, 3>>> triangulate(const Polygon &polygon,
                                                           std::string_view what);

} // namespace loamap::prep::cgal
