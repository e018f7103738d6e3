// SPDX-License-Identifier: MIT
// Plane geometry shared by the runtime (lenses, labels, routing) and the preprocessor
// (polygons, simplification): the nearest point of a segment and the even-odd ring test.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <span>

namespace loamap::planar {

/** The point of segment a-b nearest to `p`: at a + t (b - a), t in [0, 1], `distance` from p. */
struct SegmentPoint {
    double t = 0.0;
    glm::dvec2 point{0.0};
    double distance = 0.0;
};

inline SegmentPoint nearestOnSegment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    const glm::dvec2 d = b - a;
    const double len2 = glm::dot(d, d);
    const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
    const glm::dvec2 q = a + t * d;
    return {t, q, glm::distance(p, q)};
}

inline double segmentDistance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    return nearestOnSegment(p, a, b).distance;
}

/** Whether `p` is inside `ring` (closed implicitly), by even-odd crossings. */
inline bool insideRing(std::span<const glm::dvec2> ring, glm::dvec2 p) {
    bool in = false;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        const glm::dvec2 a = ring[i], b = ring[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
            in = !in;
    }
    return in;
}

} // namespace loamap::planar
