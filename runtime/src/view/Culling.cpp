// SPDX-License-Identifier: MIT
#include "Culling.h"

#include <algorithm>
#include <limits>

namespace loamap {

Frustum frustumPlanes(const glm::dmat4 &m) {
    Frustum p;
    const glm::dvec4 r0(m[0][0], m[1][0], m[2][0], m[3][0]), r1(m[0][1], m[1][1], m[2][1], m[3][1]),
        r2(m[0][2], m[1][2], m[2][2], m[3][2]), r3(m[0][3], m[1][3], m[2][3], m[3][3]);
    const glm::dvec4 rows[6] = {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 + r2, r3 - r2};
    for (int i = 0; i < 6; ++i) {
        const double len = glm::length(glm::dvec3(rows[i]));
        p[std::size_t(i)] = {glm::dvec3(rows[i]) / len, rows[i].w / len};
    }
    return p;
}

bool boxInFrustum(const Frustum &planes, const std::array<float, 6> &b) {
    for (const Plane &pl : planes) {
        const glm::dvec3 positive(pl.n.x >= 0 ? b[3] : b[0], pl.n.y >= 0 ? b[4] : b[1],
                                  pl.n.z >= 0 ? b[5] : b[2]);
        if (glm::dot(pl.n, positive) + pl.d < 0) return false;
    }
    return true;
}

bool bentBoxInFrustum(const Frustum &planes, const std::array<float, 6> &b, const Bend &bend) {
    if (!bend.active()) return boxInFrustum(planes, b);
    const float inf = std::numeric_limits<float>::infinity();
    std::array<float, 6> out{inf, inf, inf, -inf, -inf, -inf};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 2; ++k) {
                const glm::dvec3 p(b[0] + (b[3] - b[0]) * i * 0.5, b[1] + (b[4] - b[1]) * j * 0.5,
                                   k ? b[5] : b[2]);
                const glm::dvec3 q = bendPoint(bend, p);
                for (std::size_t a = 0; a < 3; ++a) {
                    out[a] = std::min(out[a], float(q[int(a)]));
                    out[a + 3] = std::max(out[a + 3], float(q[int(a)]));
                }
            }
    for (std::size_t a = 0; a < 3; ++a)
        out[a] -= 5.0f, out[a + 3] += 5.0f;
    return boxInFrustum(planes, out);
}

} // namespace loamap
