// SPDX-License-Identifier: MIT
// Polygon buffering and Boolean operations (Clipper 6, Debian's libpolyclipping-dev), in
// integer centimetres. Clipper is robust on the degenerate input real OSM data brings
// (touching rings, spikes, repeated points), which exact CGAL Boolean ops would handle too
// but at a far higher cost per cell.
#pragma once

#include "model/model.h"

#include <vector>

namespace loamap::prep::clip {

/** Union of `lines` each buffered by its own half-width (round caps and joins). */
std::vector<Polygon> bufferLines(const std::vector<std::vector<glm::dvec2>> &lines,
                                 const std::vector<double> &halfWidthsM,
                                 double arcToleranceM = 0.05);
/** Each ring simplified (Douglas–Peucker, `toleranceM`), rings smaller than the tolerance
 *  dropped, then a union that removes the self-intersections simplification may cause. */
std::vector<Polygon> simplify(const std::vector<Polygon> &polygons, double toleranceM);
/** Union of `polygons` offset by `deltaM` (negative shrinks); round or mitred corners. */
std::vector<Polygon> offset(const std::vector<Polygon> &polygons, double deltaM, bool round = true);
/** a minus b. */
std::vector<Polygon> difference(const std::vector<Polygon> &a, const std::vector<Polygon> &b);
/** a intersected with b. */
std::vector<Polygon> intersection(const std::vector<Polygon> &a, const std::vector<Polygon> &b);
/** Union. */
std::vector<Polygon> unite(const std::vector<Polygon> &a);
/** Erosion then dilation by r: removes parts thinner than 2r. `a` must be disjoint polygons
 *  (the pieces of one Boolean result): each is opened on its own. */
std::vector<Polygon> opening(const std::vector<Polygon> &a, double r);
/** Dilation then erosion by r: bridges gaps narrower than 2r. Mitred corners: building
 *  groups stay rectilinear, and round arcs would multiply the vertices Clipper must intersect
 *  (the round version took minutes on the 23k-building Monaco file). */
std::vector<Polygon> closing(const std::vector<Polygon> &a, double r);
/** The polygons with bounding boxes `boxes` in groups whose closings by r cannot meet: boxes
 *  more than 4r apart (a mitred dilation reaches at most 2r, Clipper's miter limit) are in
 *  different groups unless a chain of nearer boxes joins them. The closing of all is the
 *  union of the groups' closings, which are disjoint, and far cheaper: Clipper's offset is
 *  superlinear in the polygons of one call (4,457 footprints of one Monaco cell: 0.41 s at
 *  once, a quarter of that in groups). Each group in ascending order; the groups by their
 *  first index. */
std::vector<std::vector<std::size_t>> closingGroups(const std::vector<std::array<double, 4>> &boxes,
                                                    double r);
/** `p` cut to `box` (Sutherland–Hodgman; a concave ring may keep zero-width bridges on the
 *  box's edges, which add no area): its intersection with anything inside the box is p's, at
 *  the cost of the vertices near it. Empty outer ring: p misses the box. Runs of vertices far
 *  beyond one side are skipped without changing a bit of the result (a scan of their boxes,
 *  not four passes over them: detail::clipRingToBoxEveryVertex is the same clip over all). */
Polygon cutToBox(const Polygon &p, const std::array<double, 4> &box);
namespace detail {
/** The clip of cutToBox over every vertex of one ring (for tests: the same bits). */
Ring clipRingToBoxEveryVertex(Ring ring, const std::array<double, 4> &box);
/** The ring cutToBox clips: the middles of the runs beyond one side of `box` dropped. */
Ring withoutFarRuns(const Ring &ring, const std::array<double, 4> &box);
} // namespace detail
/** Area of a ∩ b without building the full result structure. */
double intersectionArea(const Polygon &a, const Polygon &b);

} // namespace loamap::prep::clip
