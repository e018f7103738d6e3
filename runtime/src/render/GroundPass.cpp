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

GroundPass::GroundPass(const std::array<double, 4> &boundsM) {
    const GroundGrid g = groundGrid(boundsM, groundCells(boundsM));
    constexpr gl::VertexAttribute layout[] = {{gl::kAttrPosition, 3, GL_FLOAT, 0}};
    mMesh.upload(g.positions, layout, g.indices);
}

std::uint64_t GroundPass::draw(const gl::Program &program, const glm::vec4 &colour) const {
    if (mMesh.indexCount == 0) return 0;
    program.use();
    program.set("u_colour", colour);
    gl::setPassState(gl::PassState::Background);
    gl::drawTriangles(mMesh.vao, mMesh.indexCount);
    gl::setPassState(gl::PassState::Opaque);
    return std::uint64_t(mMesh.indexCount / 3);
}

} // namespace loamap
