// SPDX-License-Identifier: MIT
// The ground under the city: without it the clear colour shows through every gap
// between blocks and every squeeze zone cut around a landmark. A flat grid over the pack's
// extent, fine enough to follow the non-linear bend, and beyond it land or water (what the pack
// says lies at each stretch of its edge) fading into the clear colour, or the fog of the bent
// views (the city does not float on a slab),
// drawn after the sky and before everything else, without depth: whatever the city draws lies
// on it. A pack with terrain needs none (the terrain is the ground).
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

/** How far beyond the box the land fades out: a sixth of the extent's longer side. */
double groundFadeM(const std::array<double, 4> &boundsM);

/** The land beyond the extent, as far as it fades: `rings` rings around the box, each side cut
 *  in `segments` where it faces the box's side (at the same points on every ring, so a vertex
 *  lies straight out from its point of the edge) and a vertex at each corner, the gaps growing
 *  geometrically from a fiftieth of the extent's longer side to twice the fade (fine near the
 *  box to follow the bend; past them the ground would be the colour it fades into, so nothing
 *  is drawn there). */
GroundGrid groundBeyond(const std::array<double, 4> &boundsM, int rings = 8, int segments = 8);

class GroundPass {
  public:
    /** `edgeWater`: the pack's EDGE samples (empty: land all round). */
    GroundPass(const std::array<double, 4> &boundsM, const std::vector<std::uint8_t> &edgeWater);
    /** The grid over the extent, the land beyond it, or both. Several packs in one frame draw
     *  every pack's land beyond first, then every grid over it. */
    enum class Part { All, Inside, Beyond };
    /** The programs (ground.vert with ground_inside*.frag over the extent, ground.frag beyond). */
    struct Programs {
        const gl::Program &inside, &beyond;
    };
    /** Draws the grid in `colour` over the extent, fading beyond it into `horizon` (so the map
     *  never shows the edge of its world); frame and bend blocks are bound by the caller.
     *  Not `bent`, the extent is one quad (the grid only follows the bend). Returns the
     *  triangles drawn. */
    std::uint64_t draw(const Programs &programs, const glm::vec4 &colour, const glm::vec4 &water,
                       const glm::vec4 &horizon, Part part = Part::All, bool bent = true) const;

    /** Samples of the edge: the pack's resampled to this many, a quarter per side; the land
     *  beyond has a segment per sample, each vertex the water of the edge point nearest it. */
    static constexpr int kEdgeSamples = 128;

  private:
    gl::Mesh mMesh;
    GLsizei mInside = 0; // the indices of the grid over the extent (then beyond it, the quad)
    GLsizei mQuad = 0;   // where the extent's quad starts (its last 6 indices)
    std::array<double, 4> mBounds;
};

/** One pack's box and its EDGE samples (empty: land all round), in the frame of a joined box. */
struct PackEdge {
    std::array<double, 4> boundsM;
    const std::vector<std::uint8_t> *water = nullptr;
};

/** The EDGE samples of the box `joined` around several packs' boxes: at each of `samples`
 *  points counter-clockwise around it from (x0, y0), a quarter per side, the sample of the
 *  pack whose box lies nearest the point (the first of equals), taken where that box's edge
 *  is nearest it, as the beyond's shader takes it. */
std::vector<std::uint8_t> joinedEdge(const std::array<double, 4> &joined,
                                     const std::vector<PackEdge> &packs,
                                     int samples = GroundPass::kEdgeSamples);

} // namespace loamap
