// SPDX-License-Identifier: MIT
#include "RingSimplify.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace loamap {

namespace {

// Squared distance of p from the segment a-b.
template <typename V> double segmentDistance2(V p, V a, V b) {
    const V d = b - a;
    const double len2 = glm::dot(d, d);
    const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
    const V q = a + t * d - p;
    return glm::dot(q, q);
}

// Marks in `keep` what Douglas-Peucker keeps strictly between i and j (both kept), `at(k)`
// giving point k; an explicit stack, so a long line cannot overflow the call stack.
template <typename At>
void douglasPeucker(std::size_t i, std::size_t j, double tolerance2, const At &at,
                    std::vector<char> &keep) {
    std::vector<std::pair<std::size_t, std::size_t>> stack{{i, j}};
    while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        double worst = -1.0;
        std::size_t w = a;
        for (std::size_t k = a + 1; k < b; ++k)
            if (const double d = segmentDistance2(at(k), at(a), at(b)); d > worst) worst = d, w = k;
        if (worst <= tolerance2) continue;
        keep[w] = 1;
        stack.push_back({a, w});
        stack.push_back({w, b});
    }
}

} // namespace

std::vector<pack::IntPoint> simplifyRing(std::span<const pack::IntPoint> ring, double tolerance) {
    const std::size_t n = ring.size();
    if (n < 3) return {};
    const auto at = [&](std::size_t k) {
        const pack::IntPoint &p = ring[k % n];
        return glm::dvec2(double(p[0]), double(p[1]));
    };
    std::size_t far = 0;
    double farD = -1.0;
    for (std::size_t k = 1; k < n; ++k)
        if (const double d = glm::dot(at(k) - at(0), at(k) - at(0)); d > farD) farD = d, far = k;
    std::vector<char> keep(n + 1, 0);
    keep[0] = keep[far] = 1;
    const double t2 = tolerance * tolerance;
    douglasPeucker(0, far, t2, at, keep);
    douglasPeucker(far, n, t2, at, keep); // point n is point 0 again
    std::vector<pack::IntPoint> out;
    for (std::size_t k = 0; k < n; ++k)
        if (keep[k]) out.push_back(ring[k]);
    if (out.size() < 3) return {};
    return out;
}

namespace {

// The open line's points Douglas-Peucker keeps, `D` the vector its distances are measured in.
template <typename D, typename V>
std::vector<V> simplifyOpen(std::span<const V> line, double tolerance) {
    const std::size_t n = line.size();
    if (n < 3) return {line.begin(), line.end()};
    std::vector<char> keep(n, 0);
    keep[0] = keep[n - 1] = 1;
    douglasPeucker(
        0, n - 1, tolerance * tolerance, [&](std::size_t k) { return D(line[k]); }, keep);
    std::vector<V> out;
    for (std::size_t k = 0; k < n; ++k)
        if (keep[k]) out.push_back(line[k]);
    return out;
}

} // namespace

std::vector<glm::vec2> simplifyLine(std::span<const glm::vec2> line, float tolerance) {
    return simplifyOpen<glm::dvec2>(line, double(tolerance));
}

std::vector<glm::dvec3> simplifyLine(std::span<const glm::dvec3> line, double tolerance) {
    return simplifyOpen<glm::dvec3>(line, tolerance);
}

} // namespace loamap
