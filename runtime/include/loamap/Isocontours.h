// SPDX-License-Identifier: MIT
// Stepped isocontour terrain (thesis ch. 5): the CPU tessellation, the reference for every
// other path. No GL.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace loamap {

/** Isovalues l_k = baseM + k * stepM for every integer k. */
struct Isovalues {
    double baseM = 0.0;
    double stepM = 10.0;
    /** q(z): the greatest isovalue <= z. */
    double quantize(double zM) const;
};

/** Isovalues for `levels` equal steps over [minM, maxM] (the base is minM). */
Isovalues isovaluesForLevels(double minM, double maxM, int levels);

struct StepVertex {
    glm::vec3 positionEnu;  ///< x, y and the original (smooth) height z at that point
    float quantizedM;       ///< height on the stepped surface
    glm::vec3 normal;       ///< of the stepped surface: up for treads, horizontal for walls
    glm::vec3 smoothNormal; ///< of the input surface at that point (for γ < 1)
};

struct SteppedMesh {
    std::vector<StepVertex> vertices;
    std::vector<std::uint32_t> indices;
    std::size_t treadTriangles = 0;
    std::size_t wallTriangles = 0;
};

/**
 * Cuts a height-field triangle mesh (z = height) into steps: per triangle, one horizontal tread
 * for every isovalue band it spans (its part of the triangle, at the band's isovalue) and one
 * vertical wall for every isoline crossing it, from the isovalue below up to the isoline
 * (thesis 5.3.2: triangle types A–E reduce to these two pieces). Heights exactly on an
 * isovalue count as above it (a symbolic perturbation), and every crossing point is computed
 * from its edge's endpoints in one canonical order, so neighbouring triangles produce
 * bit-identical shared vertices: the result is watertight for any number of levels, with no
 * output limit (the thesis' geometry-shader holes). Vertices carry both heights, so
 * height = (1 - γ) z + γ z_q interpolates smooth → stepped without re-tessellation.
 * `threads` > 1 splits the triangles; the output does not depend on it.
 */
SteppedMesh tessellateSteps(std::span<const glm::vec3> positions,
                            std::span<const std::uint32_t> indices, const Isovalues &isovalues,
                            int threads = 2, std::span<const glm::vec3> normals = {});

/** A point on an index isoline, for its altitude label. */
struct ContourAnchor {
    glm::vec3 pointEnu; ///< on the isoline (z = its value)
    float valueM;
};

/** Points on the index isolines (every `indexEvery`-th isovalue, counted from the base) of a
 *  height-field mesh: the midpoints of the isoline's pieces, at most one per value in every
 *  `spacingM` square, in triangle order (so the same mesh gives the same anchors). */
std::vector<ContourAnchor> indexContourAnchors(std::span<const glm::vec3> positions,
                                               std::span<const std::uint32_t> indices,
                                               const Isovalues &isovalues, int indexEvery,
                                               double spacingM);

} // namespace loamap
