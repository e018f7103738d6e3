// SPDX-License-Identifier: MIT
// The ground under the city: without it the clear colour shows through every gap
// between blocks and every squeeze zone cut around a landmark. A flat grid over the pack's
// extent, fine enough to follow the non-linear bend, drawn after the sky and before
// everything else, without depth: whatever the city draws lies on it. A pack with terrain
// needs none (the terrain is the ground).
#pragma once

#include "gl/Objects.h"

#include <glm/glm.hpp>

#include <array>
#include <vector>

namespace loamap {

/** Vertices (z = 0) and triangle indices of an n x n grid over bounds (x0, y0, x1, y1). */
struct GroundGrid {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
};
GroundGrid groundGrid(const std::array<double, 4> &boundsM, int cells);

/** Grid cells per side for an extent: about 20 m each, between 8 and 128. */
int groundCells(const std::array<double, 4> &boundsM);

class GroundPass {
  public:
    explicit GroundPass(const std::array<double, 4> &boundsM);
    /** Draws the grid with `program` (ground.vert/frag) in `colour`; frame and bend blocks
     *  are bound by the caller. Returns the triangles drawn. */
    std::uint64_t draw(const gl::Program &program, const glm::vec4 &colour) const;

  private:
    gl::Mesh mMesh;
};

} // namespace loamap
