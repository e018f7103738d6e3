// SPDX-License-Identifier: MIT
#include <loamap/pack/RoadRibbon.h>

#include <algorithm>
#include <cmath>

namespace loamap::pack {

namespace {

constexpr float kPi = 3.14159265358979f;

glm::vec2 rotated(glm::vec2 v, float a) {
    const float c = std::cos(a), s = std::sin(a);
    return {c * v.x - s * v.y, s * v.x + c * v.y};
}

// A fan around `centre` from direction `from` turning by `angle` (counter-clockwise when
// positive), `radius` long, in steps of at most `step`; triangles counter-clockwise.
void fan(glm::vec2 centre, glm::vec2 from, float angle, float radius, float step, RibbonMesh &out) {
    const int n = std::max(1, int(std::ceil(std::abs(angle) / step - 1e-4f)));
    const auto c = std::uint32_t(out.points.size());
    out.points.push_back(centre);
    for (int k = 0; k <= n; ++k)
        out.points.push_back(centre + radius * rotated(from, angle * float(k) / float(n)));
    for (int k = 0; k < n; ++k) {
        const std::uint32_t a = c + 1 + std::uint32_t(k), b = a + 1;
        if (angle > 0.0f)
            out.indices.insert(out.indices.end(), {c, a, b});
        else
            out.indices.insert(out.indices.end(), {c, b, a});
    }
}

} // namespace

float ribbonArcStep(float halfWidthM, float toleranceM) {
    if (!(halfWidthM > 0.0f) || !(toleranceM > 0.0f)) return kPi / 64.0f;
    const float c = std::clamp(1.0f - toleranceM / halfWidthM, -1.0f, 1.0f);
    return std::clamp(2.0f * std::acos(c), kPi / 64.0f, kPi / 2.0f);
}

void roadRibbon(std::span<const glm::vec2> line, float halfWidthM, float toleranceM,
                bool roundStart, bool roundEnd, RibbonMesh &out) {
    std::vector<glm::vec2> p;
    p.reserve(line.size());
    for (glm::vec2 q : line)
        if (p.empty() || q != p.back()) p.push_back(q);
    if (p.size() < 2 || !(halfWidthM > 0.0f)) return;
    const float w = halfWidthM, step = ribbonArcStep(halfWidthM, toleranceM);
    std::vector<glm::vec2> left(p.size() - 1); // unit normals to the left of each segment
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
        const glm::vec2 d = glm::normalize(p[i + 1] - p[i]);
        left[i] = glm::vec2(-d.y, d.x);
    }
    if (roundStart) fan(p.front(), left.front(), kPi, w, step, out);
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
        const glm::vec2 n = w * left[i];
        const auto a = std::uint32_t(out.points.size());
        out.points.insert(out.points.end(), {p[i] - n, p[i + 1] - n, p[i + 1] + n, p[i] + n});
        out.indices.insert(out.indices.end(), {a, a + 1, a + 2, a, a + 2, a + 3});
        if (i + 2 < p.size()) {
            // The join at p[i + 1], on the outer side: right for a left turn, left for a right one.
            const glm::vec2 n0 = left[i], n1 = left[i + 1];
            const float turn = std::atan2(n0.x * n1.y - n0.y * n1.x, glm::dot(n0, n1));
            if (turn > 1e-6f)
                fan(p[i + 1], -n0, turn, w, step, out);
            else if (turn < -1e-6f)
                fan(p[i + 1], n0, turn, w, step, out);
        }
    }
    if (roundEnd) fan(p.back(), -left.back(), kPi, w, step, out);
}

} // namespace loamap::pack
