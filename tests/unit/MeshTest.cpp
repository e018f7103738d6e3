// SPDX-License-Identifier: MIT
#include <loamap/testing/Mesh.h>
#include <loamap/testing/TestScenes.h>

#include <gtest/gtest.h>

#include <map>

using namespace loamap;

TEST(MeshTest, BoxIsClosedAndOutwardFacing) {
    const MeshData box = makeBox(glm::vec3(-1.0f), glm::vec3(1.0f, 2.0f, 3.0f), glm::u8vec4(255));
    EXPECT_EQ(box.triangleCount(), 12u);
    const glm::vec3 centre(0.0f, 0.5f, 1.0f);
    // Outward: each triangle's geometric normal agrees with its stored normal and points away
    // from the centre. Closed: every edge (by position) is used once in each direction.
    std::map<std::pair<std::tuple<float, float, float>, std::tuple<float, float, float>>, int>
        edges;
    auto key = [](glm::vec3 p) { return std::make_tuple(p.x, p.y, p.z); };
    for (std::size_t t = 0; t < box.indices.size(); t += 3) {
        const Vertex &a = box.vertices[box.indices[t]];
        const Vertex &b = box.vertices[box.indices[t + 1]];
        const Vertex &c = box.vertices[box.indices[t + 2]];
        const glm::vec3 n = glm::cross(b.position - a.position, c.position - a.position);
        EXPECT_GT(glm::dot(n, a.normal), 0.0f);
        EXPECT_GT(glm::dot(n, (a.position + b.position + c.position) / 3.0f - centre), 0.0f);
        for (auto [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}})
            edges[{key(p.position), key(q.position)}]++;
    }
    for (const auto &[e, count] : edges) {
        EXPECT_EQ(count, 1);
        EXPECT_EQ((edges[{e.second, e.first}]), 1);
    }
}

TEST(MeshTest, AppendOffsetsIndices) {
    MeshData a = makeGroundQuad(glm::vec2(0.0f), glm::vec2(1.0f), 0.0f, glm::u8vec4(1));
    const MeshData b = a;
    a.append(b);
    ASSERT_EQ(a.indices.size(), 12u);
    EXPECT_EQ(a.indices[6], 4u);
    EXPECT_EQ(a.vertices.size(), 8u);
}

TEST(MeshTest, BuiltinSceneLookup) {
    MeshData m;
    EXPECT_TRUE(scenes::builtinScene("box", m));
    EXPECT_EQ(m.triangleCount(), 14u);
    EXPECT_FALSE(scenes::builtinScene("nope", m));
}
