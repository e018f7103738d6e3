// SPDX-License-Identifier: MIT
// MapRenderer::groundHeight: the CPU twin of the ground the last frame drew, for gestures
// (render/RendererProbe) and apps that place things on the map.
#include "render/MapRendererImpl.h"

namespace loamap {

namespace {

// Barycentric height of `p` in triangle (a, b, c) when p lies inside it (xy).
std::optional<double> heightInTriangle(glm::dvec2 p, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::dvec2 v0 = glm::dvec2(b) - glm::dvec2(a), v1 = glm::dvec2(c) - glm::dvec2(a),
                     v2 = p - glm::dvec2(a);
    const double den = v0.x * v1.y - v1.x * v0.y;
    if (std::abs(den) < 1e-12) return std::nullopt;
    const double v = (v2.x * v1.y - v1.x * v2.y) / den, w = (v0.x * v2.y - v2.x * v0.y) / den;
    const double u = 1.0 - v - w, eps = -1e-9;
    if (u < eps || v < eps || w < eps) return std::nullopt;
    return u * a.z + v * b.z + w * c.z;
}

} // namespace

double MapRenderer::groundHeight(glm::dvec2 p) const {
    const Impl &d = *mImpl;
    const pack::Manifest &m = d.pack->manifest();
    // Beyond this pack's extent, the ground of the other pack shown there (in its frame, the
    // height carried back into this one's).
    const auto inside = [](const std::array<double, 4> &b, glm::dvec2 q) {
        return q.x >= b[0] && q.y >= b[1] && q.x <= b[2] && q.y <= b[3];
    };
    if (!d.layers.empty() && !inside(m.origin.boundsM, p))
        for (const Impl::Layer &l : d.layers) {
            const pack::Manifest &lm = l.map->manifest();
            const glm::dvec2 q(d.toLayer(lm, glm::dvec3(p, 0.0)));
            if (inside(lm.origin.boundsM, q))
                return d.fromLayer(lm, glm::dvec3(q, l.map->groundHeight(q))).z;
        }
    for (std::uint32_t t : d.lastTerrain) {
        const auto &b = m.tiles[t].boundsM;
        if (p.x < b[0] || p.y < b[1] || p.x > b[3] || p.y > b[4]) continue;
        const GpuTile *g = d.cache->resident(t);
        if (!g) continue;
        const auto &pos = g->cpuPositions;
        const auto &idx = g->cpuIndices;
        for (std::size_t i = 0; i + 2 < idx.size(); i += 3) {
            if (idx[i] >= pos.size() || idx[i + 1] >= pos.size() || idx[i + 2] >= pos.size())
                continue;
            if (auto h = heightInTriangle(p, pos[idx[i]], pos[idx[i + 1]], pos[idx[i + 2]]))
                return *h;
        }
    }
    if (!d.networkGround) d.networkGround = std::make_unique<NetworkGround>(m.roads);
    return d.networkGround->at(p);
}

} // namespace loamap
