// SPDX-License-Identifier: MIT
#include "GroundPass.h"

#include "gl/Draw.h"
#include "gl/Interface.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace loamap {

int groundCells(const std::array<double, 4> &b) {
    const double extent = std::max(b[2] - b[0], b[3] - b[1]);
    return std::clamp(int(std::ceil(extent / 20.0)), 8, 128);
}

GroundGrid groundGrid(const std::array<double, 4> &b, int cells) {
    GroundGrid g;
    const int n = std::max(cells, 1);
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            g.positions.emplace_back(float(b[0] + (b[2] - b[0]) * i / n),
                                     float(b[1] + (b[3] - b[1]) * j / n), 0.0f);
    const auto at = [n](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) // counter-clockwise seen from above
            g.indices.insert(g.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                               at(i + 1, j + 1), at(i, j + 1)});
    return g;
}

double groundFadeM(const std::array<double, 4> &b) {
    return std::max(b[2] - b[0], b[3] - b[1]) / 6.0;
}

GroundGrid groundBeyond(const std::array<double, 4> &b, int rings, int segments) {
    GroundGrid g;
    const double side = std::max(b[2] - b[0], b[3] - b[1]);
    if (!(side > 0.0) || rings < 1 || segments < 1) return g;
    // Ring k lies `gap(k)` beyond the box: 0 at k = 0, then from a fiftieth of the side to
    // twice the fade by a constant factor.
    const double first = side / 50.0;
    const double growth = std::pow(2.0 * groundFadeM(b) / first, 1.0 / std::max(1, rings - 1));
    auto gap = [&](int k) { return k == 0 ? 0.0 : first * std::pow(growth, double(k - 1)); };
    // Each ring counter-clockwise from its corner at (x0, y0): a side's points where it faces
    // the box (the same points of the box's side on every ring), then the next corner.
    const int perRing = 4 * (segments + 2);
    for (int k = 0; k <= rings; ++k) {
        const double e = gap(k);
        const double x0 = b[0] - e, y0 = b[1] - e, x1 = b[2] + e, y1 = b[3] + e;
        for (int s4 = 0; s4 < 4; ++s4) {
            const glm::dvec2 corner = s4 == 0   ? glm::dvec2(x0, y0)
                                      : s4 == 1 ? glm::dvec2(x1, y0)
                                      : s4 == 2 ? glm::dvec2(x1, y1)
                                                : glm::dvec2(x0, y1);
            g.positions.emplace_back(float(corner.x), float(corner.y), 0.0f);
            for (int j = 0; j <= segments; ++j) {
                const double t = double(j) / segments;
                const glm::dvec2 p = s4 == 0   ? glm::dvec2(b[0] + (b[2] - b[0]) * t, y0)
                                     : s4 == 1 ? glm::dvec2(x1, b[1] + (b[3] - b[1]) * t)
                                     : s4 == 2 ? glm::dvec2(b[2] - (b[2] - b[0]) * t, y1)
                                               : glm::dvec2(x0, b[3] - (b[3] - b[1]) * t);
                g.positions.emplace_back(float(p.x), float(p.y), 0.0f);
            }
        }
    }
    for (int k = 0; k < rings; ++k)
        for (int s = 0; s < perRing; ++s) {
            const auto in0 = std::uint32_t(k * perRing + s),
                       in1 = std::uint32_t(k * perRing + (s + 1) % perRing);
            const auto out0 = in0 + std::uint32_t(perRing), out1 = in1 + std::uint32_t(perRing);
            g.indices.insert(g.indices.end(), {in0, out0, out1, in0, out1, in1});
        }
    return g;
}

namespace {

// Where the box's edge is nearest p: the side p lies furthest beyond (or nearest to, from
// within), and how far along it, counter-clockwise from (x0, y0): 0..4, a unit a side.
double edgeAlong(glm::dvec2 p, const std::array<double, 4> &b) {
    const glm::dvec2 q(std::clamp(p.x, b[0], b[2]), std::clamp(p.y, b[1], b[3]));
    const double sx = std::max(b[2] - b[0], 1e-3), sy = std::max(b[3] - b[1], 1e-3);
    const double beyond[4] = {b[1] - p.y, p.x - b[2], p.y - b[3], b[0] - p.x};
    const int s = int(std::max_element(beyond, beyond + 4) - beyond);
    return s == 0   ? (q.x - b[0]) / sx
           : s == 1 ? 1.0 + (q.y - b[1]) / sy
           : s == 2 ? 2.0 + (b[2] - q.x) / sx
                    : 3.0 + (b[3] - q.y) / sy;
}

} // namespace

std::vector<std::uint8_t> joinedEdge(const std::array<double, 4> &u,
                                     const std::vector<PackEdge> &packs, int samples) {
    std::vector<std::uint8_t> out(std::size_t(std::max(samples, 0)), 0);
    for (int i = 0; i < samples; ++i) {
        // The sample's point on the joined box, a quarter of the samples per side.
        const double t = 4.0 * (double(i) + 0.5) / samples, f = t - std::floor(t);
        const int side = std::min(3, int(t));
        const glm::dvec2 p = side == 0   ? glm::dvec2(u[0] + (u[2] - u[0]) * f, u[1])
                             : side == 1 ? glm::dvec2(u[2], u[1] + (u[3] - u[1]) * f)
                             : side == 2 ? glm::dvec2(u[2] - (u[2] - u[0]) * f, u[3])
                                         : glm::dvec2(u[0], u[3] - (u[3] - u[1]) * f);
        const PackEdge *best = nullptr;
        double bestD = 1e300;
        for (const PackEdge &e : packs) {
            const auto &b = e.boundsM;
            const double dx = std::max({b[0] - p.x, p.x - b[2], 0.0}),
                         dy = std::max({b[1] - p.y, p.y - b[3], 0.0});
            if (dx * dx + dy * dy < bestD) bestD = dx * dx + dy * dy, best = &e;
        }
        if (!best || !best->water || best->water->empty()) continue;
        const double along = edgeAlong(p, best->boundsM);
        const std::size_t n = best->water->size();
        out[std::size_t(i)] = (*best->water)[std::min(n - 1, std::size_t(along / 4.0 * double(n)))];
    }
    return out;
}

namespace {

// Water (1) or land (0) at the edge point nearest p (outside the box): the samples, counter-
// clockwise around the box from (x0, y0), a quarter per side, mixed between the two nearest.
float edgeWaterAt(glm::dvec2 p, const std::array<double, 4> &b,
                  const std::array<float, GroundPass::kEdgeSamples> &edge) {
    const double along = edgeAlong(p, b);
    constexpr int n = GroundPass::kEdgeSamples;
    const double i = along * (n / 4) - 0.5; // sample k's centre at (k + 0.5) / (n / 4)
    const double k0 = std::floor(i);
    const auto sample = [&](double k) { return edge[std::size_t((int(k) % n + n) % n)]; };
    return float(glm::mix(double(sample(k0)), double(sample(k0 + 1.0)), i - k0));
}

} // namespace

GroundPass::GroundPass(const std::array<double, 4> &boundsM,
                       const std::vector<std::uint8_t> &edgeWater)
    : mBounds(boundsM) {
    // The pack's samples, resampled (both counter-clockwise from (x0, y0)).
    std::array<float, kEdgeSamples> edge{};
    for (int i = 0; i < kEdgeSamples && !edgeWater.empty(); ++i) {
        const auto k = std::size_t((double(i) + 0.5) / kEdgeSamples * double(edgeWater.size()));
        edge[std::size_t(i)] = edgeWater[std::min(k, edgeWater.size() - 1)] ? 1.0f : 0.0f;
    }
    GroundGrid g = groundGrid(boundsM, groundCells(boundsM));
    // Beyond: a segment per sample, each vertex with the water of the edge point nearest it
    // (the fragment stage interpolates it, with no lookups of its own).
    const GroundGrid beyond = groundBeyond(boundsM, 8, kEdgeSamples / 4);
    mInside = GLsizei(g.indices.size());
    const auto base = std::uint32_t(g.positions.size());
    g.positions.insert(g.positions.end(), beyond.positions.begin(), beyond.positions.end());
    for (std::uint32_t k : beyond.indices)
        g.indices.push_back(base + k);
    const GroundGrid quad = groundGrid(boundsM, 1);
    mQuad = GLsizei(g.indices.size());
    const auto quadBase = std::uint32_t(g.positions.size());
    g.positions.insert(g.positions.end(), quad.positions.begin(), quad.positions.end());
    for (std::uint32_t k : quad.indices)
        g.indices.push_back(quadBase + k);
    struct Vertex {
        glm::vec3 position;
        float water;
    };
    std::vector<Vertex> vertices;
    vertices.reserve(g.positions.size());
    for (std::size_t i = 0; i < g.positions.size(); ++i) {
        const bool outside = i >= base && i < quadBase;
        vertices.push_back(
            {g.positions[i],
             outside ? edgeWaterAt(glm::dvec2(g.positions[i]), boundsM, edge) : 0.0f});
    }
    constexpr gl::VertexAttribute layout[] = {
        {gl::kAttrPosition, 3, GL_FLOAT, offsetof(Vertex, position)},
        {gl::kAttrColor, 1, GL_FLOAT, offsetof(Vertex, water)}};
    mMesh.upload(vertices, layout, g.indices);
}

std::uint64_t GroundPass::draw(const Programs &programs, const glm::vec4 &colour,
                               const glm::vec4 &water, const glm::vec4 &horizon, Part part,
                               bool bent) const {
    if (mMesh.indexCount == 0) return 0;
    gl::setPassState(gl::PassState::Background);
    mMesh.vao.bind();
    GLsizei drawn = 0;
    if (part != Part::Beyond) { // the grid over the extent: the paper
        programs.inside.use();
        programs.inside.set("u_colour", colour);
        const GLsizei first = bent ? 0 : mQuad, count = bent ? mInside : 6;
        gl::drawBoundRange(count, std::size_t(first));
        drawn += count;
    }
    if (part != Part::Inside && mQuad > mInside) { // the beyond: land or water fading
        const gl::Program &p = programs.beyond;
        p.use();
        p.set("u_colour", colour);
        p.set("u_water", water);
        p.set("u_horizon", horizon);
        p.set("u_extent", glm::vec4(float(mBounds[0]), float(mBounds[1]), float(mBounds[2]),
                                    float(mBounds[3])));
        p.set("u_fadeM", float(groundFadeM(mBounds)));
        gl::drawBoundRange(mQuad - mInside, std::size_t(mInside));
        drawn += mQuad - mInside;
    }
    gl::unbindVertexArray();
    gl::setPassState(gl::PassState::Opaque);
    return std::uint64_t(drawn / 3);
}

} // namespace loamap
