// SPDX-License-Identifier: MIT
#include "GroundPass.h"

#include "gl/Draw.h"
#include "gl/Interface.h"

#include <algorithm>
#include <cmath>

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
    const int perRing = 4 * segments;
    for (int k = 0; k <= rings; ++k) {
        const double e = gap(k);
        const double x0 = b[0] - e, y0 = b[1] - e, x1 = b[2] + e, y1 = b[3] + e;
        for (int s = 0; s < perRing; ++s) { // counter-clockwise from (x0, y0)
            const int side4 = s / segments;
            const double t = double(s % segments) / segments;
            const double x = side4 == 0   ? x0 + (x1 - x0) * t
                             : side4 == 1 ? x1
                             : side4 == 2 ? x1 - (x1 - x0) * t
                                          : x0;
            const double y = side4 == 0   ? y0
                             : side4 == 1 ? y0 + (y1 - y0) * t
                             : side4 == 2 ? y1
                                          : y1 - (y1 - y0) * t;
            g.positions.emplace_back(float(x), float(y), 0.0f);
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

GroundPass::GroundPass(const std::array<double, 4> &boundsM,
                       const std::vector<std::uint8_t> &edgeWater)
    : mBounds(boundsM) {
    // The pack's samples, resampled to the shader's (both counter-clockwise from (x0, y0)).
    for (int i = 0; i < kEdgeSamples && !edgeWater.empty(); ++i) {
        const auto k = std::size_t((double(i) + 0.5) / kEdgeSamples * double(edgeWater.size()));
        mEdge[std::size_t(i / 4)][i % 4] =
            edgeWater[std::min(k, edgeWater.size() - 1)] ? 1.0f : 0.0f;
    }
    GroundGrid g = groundGrid(boundsM, groundCells(boundsM));
    const GroundGrid beyond = groundBeyond(boundsM);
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
    constexpr gl::VertexAttribute layout[] = {{gl::kAttrPosition, 3, GL_FLOAT, 0}};
    mMesh.upload(g.positions, layout, g.indices);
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
        p.setVec4Array("u_edge", &mEdge[0].x, int(mEdge.size()));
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
