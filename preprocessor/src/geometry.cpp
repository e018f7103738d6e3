// SPDX-License-Identifier: MIT
#include "model.h"

#include <limits>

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

std::array<double, 4> bounds(const Polygon &p) {
    const double inf = std::numeric_limits<double>::infinity();
    std::array<double, 4> b{inf, inf, -inf, -inf};
    for (const auto &v : p.outer) {
        b[0] = std::min(b[0], v.x), b[1] = std::min(b[1], v.y);
        b[2] = std::max(b[2], v.x), b[3] = std::max(b[3], v.y);
    }
    return b;
}

} // namespace loamap::prep
