// SPDX-License-Identifier: MIT
#include <loamap/testing/Mesh.h>

namespace loamap {

void MeshData::append(const MeshData &other) {
    const auto base = static_cast<std::uint32_t>(vertices.size());
    vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
    indices.reserve(indices.size() + other.indices.size());
    for (std::uint32_t i : other.indices)
        indices.push_back(base + i);
}

namespace {

// Adds quad a-b-c-d (counter-clockwise seen from the side `normal` points to).
void addQuad(MeshData &m, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 normal,
             glm::u8vec4 color) {
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    for (glm::vec3 p : {a, b, c, d})
        m.vertices.push_back({p, normal, color});
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u})
        m.indices.push_back(base + i);
}

} // namespace

MeshData makeBox(glm::vec3 lo, glm::vec3 hi, glm::u8vec4 color) {
    MeshData m;
    const glm::vec3 p000(lo.x, lo.y, lo.z), p100(hi.x, lo.y, lo.z), p110(hi.x, hi.y, lo.z),
        p010(lo.x, hi.y, lo.z), p001(lo.x, lo.y, hi.z), p101(hi.x, lo.y, hi.z),
        p111(hi.x, hi.y, hi.z), p011(lo.x, hi.y, hi.z);
    addQuad(m, p001, p101, p111, p011, glm::vec3(0, 0, 1), color);  // top
    addQuad(m, p000, p010, p110, p100, glm::vec3(0, 0, -1), color); // bottom
    addQuad(m, p000, p100, p101, p001, glm::vec3(0, -1, 0), color); // south
    addQuad(m, p110, p010, p011, p111, glm::vec3(0, 1, 0), color);  // north
    addQuad(m, p100, p110, p111, p101, glm::vec3(1, 0, 0), color);  // east
    addQuad(m, p010, p000, p001, p011, glm::vec3(-1, 0, 0), color); // west
    return m;
}

MeshData makeGroundQuad(glm::vec2 lo, glm::vec2 hi, float z, glm::u8vec4 color) {
    MeshData m;
    addQuad(m, glm::vec3(lo.x, lo.y, z), glm::vec3(hi.x, lo.y, z), glm::vec3(hi.x, hi.y, z),
            glm::vec3(lo.x, hi.y, z), glm::vec3(0, 0, 1), color);
    return m;
}

} // namespace loamap
