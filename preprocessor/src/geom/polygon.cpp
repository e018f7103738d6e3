// SPDX-License-Identifier: MIT
#include "geom/polygon.h"

#include <loamap/Planar.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace loamap::prep {

double signedArea(const Ring &r) {
    double a = 0.0;
    for (std::size_t i = 0, n = r.size(); i < n; ++i) {
        const glm::dvec2 &p = r[i];
        const glm::dvec2 &q = r[(i + 1) % n];
        a += p.x * q.y - q.x * p.y;
    }
    return 0.5 * a;
}

double area(const Polygon &p) {
    double a = std::abs(signedArea(p.outer));
    for (const Ring &h : p.holes)
        a -= std::abs(signedArea(h));
    return a;
}

namespace {
// Sum of area-weighted centroids (times 6A) of one ring, with its signed area.
void ringMoments(const Ring &r, double &a, glm::dvec2 &m) {
    for (std::size_t i = 0, n = r.size(); i < n; ++i) {
        const glm::dvec2 &p = r[i];
        const glm::dvec2 &q = r[(i + 1) % n];
        const double c = p.x * q.y - q.x * p.y;
        a += 0.5 * c;
        m += (p + q) * c;
    }
}
} // namespace

glm::dvec2 centroid(const Polygon &p) {
    double a = 0.0;
    glm::dvec2 m(0.0);
    // Holes are clockwise, so their moments subtract on their own.
    ringMoments(p.outer, a, m);
    for (const Ring &h : p.holes)
        ringMoments(h, a, m);
    if (std::abs(a) < 1e-12) {
        glm::dvec2 s(0.0);
        for (const auto &v : p.outer)
            s += v;
        return p.outer.empty() ? s : s / double(p.outer.size());
    }
    return m / (6.0 * a);
}

bool contains(const Polygon &poly, glm::dvec2 p) {
    if (poly.outer.size() < 3 || !planar::insideRing(poly.outer, p)) return false;
    for (const Ring &h : poly.holes)
        if (h.size() >= 3 && planar::insideRing(h, p)) return false;
    return true;
}

std::array<double, 4> bounds(const Polygon &p) {
    const double inf = std::numeric_limits<double>::infinity();
    std::array<double, 4> b{inf, inf, -inf, -inf};
    for (const auto &v : p.outer) {
        b[0] = std::min(b[0], v.x), b[1] = std::min(b[1], v.y);
        b[2] = std::max(b[2], v.x), b[3] = std::max(b[3], v.y);
    }
    return b;
}

namespace {

// Marks the vertices of [first, last] that Douglas–Peucker keeps (iterative: long lines).
void douglasPeucker(const std::vector<glm::dvec2> &pts, std::size_t first, std::size_t last,
                    double tol, std::vector<bool> &keep) {
    std::vector<std::pair<std::size_t, std::size_t>> stack{{first, last}};
    while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        double worst = -1.0;
        std::size_t at = a;
        for (std::size_t i = a + 1; i < b; ++i)
            if (const double d = planar::segmentDistance(pts[i], pts[a], pts[b]); d > worst)
                worst = d, at = i;
        if (worst > tol) {
            keep[at] = true;
            stack.push_back({a, at});
            stack.push_back({at, b});
        }
    }
}

} // namespace

std::vector<glm::dvec2> simplifyLine(const std::vector<glm::dvec2> &line, double tol) {
    if (line.size() <= 2 || tol <= 0.0) return line;
    std::vector<bool> keep(line.size(), false);
    keep.front() = keep.back() = true;
    douglasPeucker(line, 0, line.size() - 1, tol, keep);
    std::vector<glm::dvec2> out;
    for (std::size_t i = 0; i < line.size(); ++i)
        if (keep[i]) out.push_back(line[i]);
    return out;
}

Ring simplifyRing(const Ring &ring, double tol) {
    if (ring.size() <= 3 || tol <= 0.0) return ring;
    // Split at vertex 0 and the vertex farthest from it: two open lines.
    std::size_t far = 0;
    for (std::size_t i = 1; i < ring.size(); ++i)
        if (glm::distance(ring[i], ring[0]) > glm::distance(ring[far], ring[0])) far = i;
    std::vector<glm::dvec2> closed(ring.begin(), ring.end());
    closed.push_back(ring[0]);
    std::vector<bool> keep(closed.size(), false);
    keep[0] = keep[far] = keep.back() = true;
    douglasPeucker(closed, 0, far, tol, keep);
    douglasPeucker(closed, far, closed.size() - 1, tol, keep);
    Ring out;
    for (std::size_t i = 0; i + 1 < closed.size(); ++i)
        if (keep[i]) out.push_back(closed[i]);
    return out;
}

std::array<float, 4> unionBounds(const std::vector<Polygon> &shapes) {
    const float inf = std::numeric_limits<float>::infinity();
    std::array<float, 4> u{inf, inf, -inf, -inf};
    for (const Polygon &p : shapes) {
        auto b = bounds(p);
        u[0] = std::min(u[0], float(b[0])), u[1] = std::min(u[1], float(b[1]));
        u[2] = std::max(u[2], float(b[2])), u[3] = std::max(u[3], float(b[3]));
    }
    return u;
}

} // namespace loamap::prep
