// SPDX-License-Identifier: MIT
// Woods as the thesis makes them (3.8.2), derived in the decode workers from a wood's rings so
// the pack stays small: outline points inserted and jittered, interior points inserted and
// their heights perturbed, every choice a hash of the position (deterministic: the same pack
// gives the same wood on every device). Shared by the decoder and the writer, which counts
// the triangles the decoder will make.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace loamap::pack {

/** Point spacing of a wood's canopy: about 12 points across it, 5..50 m. */
float canopySpacingM(float outerAreaM2);

/** A wood's decoded geometry. */
struct WoodMesh {
    std::vector<glm::vec3> positions, normals;
    std::vector<std::uint32_t> indices;
};

/**
 * The canopy and walls of a wood. `v` holds the rings
 * (`counts`: outer counter-clockwise first, holes clockwise), `cap` a triangulation of them
 * (indices into `v`, counter-clockwise). Triangle edges longer than the spacing are split at
 * their midpoints, pass after pass (an edge's split depends only on the edge, so neighbours
 * agree and the canopy has no cracks); the midpoint of an outline edge of at most two
 * spacings moves outward by up to a fifth of the shorter of that edge and the spacing (once
 * per point: its halves split no more). Heights: base + (top - base) *
 * (0.8 + 0.4 noise); normals from the bumps. Walls follow the jittered outline. `relief`
 * false: only the outline's edges split (the same outline, no inner points), for a far
 * version in which the bumps are within a pixel.
 */
void woodCanopy(const std::vector<glm::vec2> &v, const std::vector<std::uint32_t> &counts,
                const std::vector<std::uint32_t> &cap, float base, float top, WoodMesh &out,
                bool relief = true);

} // namespace loamap::pack
