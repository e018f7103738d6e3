// SPDX-License-Identifier: MIT
// An item's triangles left out where its prisms make them again (features/mesh.h,
// leaveOutTriangles): put back they are the triangles extrude, flat and fuzzyWood made, bit for
// bit; the codecs and the wire give the same bytes with them left out; an item whose triangles are
// not its prisms' keeps them.
#include "features/scene.h"
#include "split/SceneWire.h"
#include "tiles/codec/MeshEncoders.h"

#include <gtest/gtest.h>

using namespace loamap;
using namespace loamap::prep;

namespace {

// A building with a courtyard and a bottom, a flat road, a wood, a block of two parts, and a
// two-vertex sliver whose cap CGAL cannot make (walls only; the prism codec stores it as a
// mesh, since it does not quantize to a ring).
std::vector<ItemMesh> items() {
    std::vector<ItemMesh> out(5);
    extrude(out[0],
            Polygon{{{0, 0}, {30, 0}, {30, 20}, {0, 20}}, {{{10, 5}, {10, 15}, {20, 15}, {20, 5}}}},
            2.0f, 18.5f, true);
    flat(out[1], Polygon{{{0, 30}, {40, 30}, {40, 34}, {20, 36}, {0, 34}}, {}}, 0.41f);
    fuzzyWood(out[2], Polygon{{{50, 0}, {80, 0}, {85, 20}, {60, 30}, {50, 20}}, {}});
    extrude(out[3], Polygon{{{0, 50}, {10, 50}, {10, 60}, {0, 60}}, {}}, 0.0f, 7.25f);
    extrude(out[3], Polygon{{{20, 50}, {30, 50}, {25, 58}}, {}}, 0.0f, 7.25f);
    extrude(out[4], Polygon{{{0, 70}, {0.5, 70.01}}, {}}, 0.0f, 3.0f);
    for (std::size_t i = 0; i < out.size(); ++i) {
        out[i].featureId = std::uint32_t(i + 1);
        finishBounds(out[i]);
    }
    return out;
}

std::vector<const ItemMesh *> pointers(const std::vector<ItemMesh> &v) {
    std::vector<const ItemMesh *> out;
    for (const ItemMesh &m : v)
        out.push_back(&m);
    return out;
}

} // namespace

TEST(LeftOutTrianglesTest, PutBackTheyAreTheTrianglesTheShapesMade) {
    const std::vector<ItemMesh> made = items();
    for (std::size_t i = 0; i < made.size(); ++i) {
        SCOPED_TRACE("item " + std::to_string(i));
        ASSERT_FALSE(made[i].geo().indices.empty());
        ItemMesh m = made[i];
        leaveOutTriangles(m.geo());
        EXPECT_TRUE(m.geo().trianglesLeftOut);
        EXPECT_TRUE(m.geo().positions.empty() && m.geo().normals.empty() &&
                    m.geo().indices.empty());
        EXPECT_EQ(m.triangleCount(), made[i].triangleCount());
        EXPECT_TRUE(m.hasIndices());
        ItemMesh scratch;
        const ItemMesh &full = withTriangles(m, scratch);
        EXPECT_EQ(&full, &scratch);
        EXPECT_EQ(full.geo().positions, made[i].geo().positions);
        EXPECT_EQ(full.geo().normals, made[i].geo().normals);
        EXPECT_EQ(full.geo().indices, made[i].geo().indices);
        putBackTriangles(m.geo());
        EXPECT_FALSE(m.geo().trianglesLeftOut);
        EXPECT_EQ(m.geo().positions, made[i].geo().positions);
        EXPECT_EQ(m.geo().indices, made[i].geo().indices);
    }
}

TEST(LeftOutTrianglesTest, TheCodecsAndTheWireGiveTheSameBytes) {
    const std::vector<ItemMesh> made = items();
    std::vector<ItemMesh> left = made;
    for (ItemMesh &m : left)
        leaveOutTriangles(m.geo());
    const auto a = encodePrisms(pointers(made), 0.05, 0.01);
    const auto b = encodePrisms(pointers(left), 0.05, 0.01);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->bytes, b->bytes);
    EXPECT_EQ(a->triangles, b->triangles);
    const TileGeometry ga = mergeItems(pointers(made)), gb = mergeItems(pointers(left));
    EXPECT_EQ(ga.positions, gb.positions);
    EXPECT_EQ(ga.normals, gb.normals);
    EXPECT_EQ(ga.indices, gb.indices);
    EXPECT_EQ(ga.featureIds, gb.featureIds);
    // On the wire: still left out, and the same once put back.
    for (std::size_t i = 0; i < left.size(); ++i) {
        wire::Writer w;
        wire::write(w, left[i]);
        wire::Reader r(w.bytes());
        ItemMesh back;
        ASSERT_TRUE(wire::read(r, back));
        EXPECT_TRUE(back.geo().trianglesLeftOut);
        EXPECT_EQ(back.triangleCount(), made[i].triangleCount());
        putBackTriangles(back.geo());
        EXPECT_EQ(back.geo().positions, made[i].geo().positions);
        EXPECT_EQ(back.geo().indices, made[i].geo().indices);
    }
}

TEST(LeftOutTrianglesTest, TrianglesThatAreNotThePrismsAreKept) {
    std::vector<ItemMesh> made = items();
    // Moved after it was made (as draping does): the prisms no longer make these triangles.
    ItemMesh moved = made[0];
    moved.geo().positions[0].z += 0.5f;
    leaveOutTriangles(moved.geo());
    EXPECT_FALSE(moved.geo().trianglesLeftOut);
    EXPECT_FALSE(moved.geo().positions.empty());
    // A model's own mesh has no prisms.
    ItemMesh model;
    model.geo().positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 1}};
    model.geo().normals.assign(3, {0, 0, 1});
    model.geo().indices = {0, 1, 2};
    leaveOutTriangles(model.geo());
    EXPECT_FALSE(model.geo().trianglesLeftOut);
    EXPECT_EQ(model.triangleCount(), 1u);
}
