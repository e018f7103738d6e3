// SPDX-License-Identifier: MIT
// Plane geometry in local ENU metres (glm::dvec2): rings and polygons, area, centroid,
// bounds, point in polygon, simplification.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <vector>

namespace loamap::prep {

using Ring = std::vector<glm::dvec2>; ///< closed implicitly (last != first)

/** Outer ring counter-clockwise, holes clockwise. */
struct Polygon {
    Ring outer;
    std::vector<Ring> holes;
};

double signedArea(const Ring &ring);
double area(const Polygon &polygon);
/** Area-weighted centroid of the outer ring minus holes. */
glm::dvec2 centroid(const Polygon &polygon);
std::array<double, 4> bounds(const Polygon &polygon);
/** Whether two boxes (x0, y0, x1, y1) meet (touching counts). */
inline bool boxesMeet(const std::array<double, 4> &a, const std::array<double, 4> &b) {
    return a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3];
}
/** Whether `p` lies inside the outer ring and in no hole (even-odd crossings). */
bool contains(const Polygon &polygon, glm::dvec2 p);
/** Douglas–Peucker: the vertices of `line` that keep it within `toleranceM`; ends kept. */
std::vector<glm::dvec2> simplifyLine(const std::vector<glm::dvec2> &line, double toleranceM);
/** The same for a closed ring (split at its two mutually farthest-apart vertices). */
Ring simplifyRing(const Ring &ring, double toleranceM);

/** A polyline, and whether each of its ends is a cut (by a box) rather than its own. */
struct CutLine {
    std::vector<glm::dvec2> points;
    bool cutStart = false, cutEnd = false;
};

/** The bounding box of `shapes` (x0, y0, x1, y1). */
std::array<float, 4> unionBounds(const std::vector<Polygon> &shapes);

} // namespace loamap::prep
