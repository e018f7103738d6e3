// SPDX-License-Identifier: MIT
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace loamap {

/** One interleaved vertex as uploaded to the GPU (28 bytes). */
struct Vertex {
    glm::vec3 position; ///< metres, relative to the mesh origin
    glm::vec3 normal;   ///< unit normal, ENU
    glm::u8vec4 color;  ///< sRGB albedo + alpha
};
static_assert(sizeof(Vertex) == 28, "Vertex is uploaded as-is; keep it packed");

/** An indexed triangle list. */
struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;

    /** Appends `other`, offsetting its indices. */
    void append(const MeshData &other);
    std::size_t triangleCount() const noexcept { return indices.size() / 3; }
};

/** An axis-aligned box from `minEnu` to `maxEnu` with outward flat normals (6 quads). */
MeshData makeBox(glm::vec3 minEnu, glm::vec3 maxEnu, glm::u8vec4 color);

/** A horizontal rectangle at height `z`, normal up. */
MeshData makeGroundQuad(glm::vec2 minEnu, glm::vec2 maxEnu, float z, glm::u8vec4 color);

} // namespace loamap
