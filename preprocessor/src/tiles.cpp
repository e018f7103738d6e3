// SPDX-License-Identifier: MIT
#include "tiles.h"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <loamap/Parallel.h>
#include <limits>
#include <sstream>

namespace loamap::prep {

Result<std::vector<std::uint8_t>> encodeGlb(const std::vector<const ItemMesh*>& items, int quantizationBits,
                                            std::uint32_t& triangleCount) {
    std::size_t points = 0, faces = 0;
    for (const ItemMesh* m : items) points += m->positions.size(), faces += m->indices.size() / 3;
    draco::Mesh mesh;
    mesh.set_num_points(static_cast<std::uint32_t>(points));
    auto addAttr = [&](draco::GeometryAttribute::Type type, int comps) {
        draco::GeometryAttribute a;
        a.Init(type, nullptr, static_cast<std::int8_t>(comps), draco::DT_FLOAT32, false, sizeof(float) * comps, 0);
        return mesh.AddAttribute(a, true, static_cast<std::uint32_t>(points));
    };
    const int pos = addAttr(draco::GeometryAttribute::POSITION, 3);
    const int nrm = addAttr(draco::GeometryAttribute::NORMAL, 3);
    const int fid = addAttr(draco::GeometryAttribute::GENERIC, 1);
    std::uint32_t base = 0;
    for (const ItemMesh* m : items) {
        const float id = static_cast<float>(m->featureId); // exact: ids are < 2^24
        for (std::size_t i = 0; i < m->positions.size(); ++i) {
            const draco::AttributeValueIndex v(base + static_cast<std::uint32_t>(i));
            mesh.attribute(pos)->SetAttributeValue(v, &m->positions[i][0]);
            mesh.attribute(nrm)->SetAttributeValue(v, &m->normals[i][0]);
            mesh.attribute(fid)->SetAttributeValue(v, &id);
        }
        for (std::size_t t = 0; t + 2 < m->indices.size(); t += 3) {
            draco::Mesh::Face f;
            for (int c = 0; c < 3; ++c) f[c] = draco::PointIndex(base + m->indices[t + c]);
            mesh.AddFace(f);
        }
        base += static_cast<std::uint32_t>(m->positions.size());
    }
    draco::Encoder encoder;
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, quantizationBits);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, 8);
    encoder.SetSpeedOptions(5, 5);
    draco::EncoderBuffer encoded;
    if (auto st = encoder.EncodeMeshToBuffer(mesh, &encoded); !st.ok())
        return fail(ErrorCode::Internal, std::string("Draco encode failed: ") + st.error_msg());

    // Decode once: the glTF accessors must state the decoded point count and bounds (the
    // edgebreaker may split non-manifold vertices), and this proves the tile decodes.
    draco::DecoderBuffer db;
    db.Init(encoded.data(), encoded.size());
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&db);
    if (!decoded.ok()) return fail(ErrorCode::Internal, "Draco round trip failed");
    const draco::Mesh& dm = *decoded.value();
    std::vector<double> lo(3, std::numeric_limits<double>::infinity()), hi(3, -std::numeric_limits<double>::infinity());
    const draco::PointAttribute* dpos = dm.GetNamedAttribute(draco::GeometryAttribute::POSITION);
    for (draco::PointIndex i(0); i < dm.num_points(); ++i) {
        float v[3];
        dpos->ConvertValue<float, 3>(dpos->mapped_index(i), v);
        for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], double(v[c])), hi[c] = std::max(hi[c], double(v[c]));
    }
    triangleCount = dm.num_faces();

    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "loamap-pack";
    tinygltf::Buffer buffer;
    buffer.data.assign(encoded.data(), encoded.data() + encoded.size());
    while (buffer.data.size() % 4) buffer.data.push_back(0);
    model.buffers.push_back(buffer);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = 0;
    view.byteLength = encoded.size();
    model.bufferViews.push_back(view);
    auto accessor = [&](int type, int componentType, std::size_t count) {
        tinygltf::Accessor a;
        a.bufferView = -1; // data lives in the Draco stream
        a.type = type;
        a.componentType = componentType;
        a.count = count;
        model.accessors.push_back(a);
        return int(model.accessors.size() - 1);
    };
    const int aPos = accessor(TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, dm.num_points());
    model.accessors[aPos].minValues = lo;
    model.accessors[aPos].maxValues = hi;
    const int aNrm = accessor(TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, dm.num_points());
    const int aFid = accessor(TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_FLOAT, dm.num_points());
    const int aIdx = accessor(TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, std::size_t(dm.num_faces()) * 3);
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.indices = aIdx;
    prim.attributes = {{"POSITION", aPos}, {"NORMAL", aNrm}, {"_FEATURE_ID_0", aFid}};
    tinygltf::Value::Object dracoAttrs{
        {"POSITION", tinygltf::Value(int(mesh.attribute(pos)->unique_id()))},
        {"NORMAL", tinygltf::Value(int(mesh.attribute(nrm)->unique_id()))},
        {"_FEATURE_ID_0", tinygltf::Value(int(mesh.attribute(fid)->unique_id()))}};
    tinygltf::Value::Object ext{{"bufferView", tinygltf::Value(0)}, {"attributes", tinygltf::Value(dracoAttrs)}};
    prim.extensions["KHR_draco_mesh_compression"] = tinygltf::Value(ext);
    tinygltf::Mesh gm;
    gm.primitives.push_back(prim);
    model.meshes.push_back(gm);
    tinygltf::Node node;
    node.mesh = 0;
    // ENU is z-up; glTF is y-up: (x, y, z) -> (x, z, -y), column-major.
    node.matrix = {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1};
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes = {0};
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    model.extensionsUsed = {"KHR_draco_mesh_compression"};
    model.extensionsRequired = {"KHR_draco_mesh_compression"};

    std::ostringstream out;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, out, false, true))
        return fail(ErrorCode::Internal, "tinygltf could not write the tile");
    const std::string s = out.str();
    return std::vector<std::uint8_t>(s.begin(), s.end());
}

namespace {

struct Node {
    std::uint32_t level, x, y;
    std::array<double, 4> b;
    std::vector<std::uint32_t> items;
};

} // namespace

Result<void> tileLoa(const std::vector<ItemMesh>& items, std::uint32_t loa, const std::array<double, 4>& boundsM,
                     const Settings& s, TileSet& out) {
    // Quadtree by item centre: each item lives in exactly one leaf (no splitting of meshes),
    // so a tile's bounds are the union of its items' bounds.
    std::vector<Node> leaves;
    std::vector<Node> stack;
    Node root{0, 0, 0, boundsM, {}};
    for (std::uint32_t i = 0; i < items.size(); ++i) root.items.push_back(i);
    stack.push_back(std::move(root));
    while (!stack.empty()) {
        Node n = std::move(stack.back());
        stack.pop_back();
        std::size_t tris = 0;
        for (auto i : n.items) tris += items[i].indices.size() / 3;
        if (tris <= s.maxTileTriangles || n.items.size() <= 1 || n.level >= 12) {
            if (!n.items.empty()) leaves.push_back(std::move(n));
            continue;
        }
        const double mx = 0.5 * (n.b[0] + n.b[2]), my = 0.5 * (n.b[1] + n.b[3]);
        Node kids[4];
        for (int q = 0; q < 4; ++q) {
            const int qx = q & 1, qy = q >> 1;
            kids[q] = Node{n.level + 1, n.x * 2 + qx, n.y * 2 + qy,
                           {qx ? mx : n.b[0], qy ? my : n.b[1], qx ? n.b[2] : mx, qy ? n.b[3] : my}, {}};
        }
        for (auto i : n.items) {
            const auto& ib = items[i].boundsM;
            const double cx = 0.5 * (ib[0] + ib[3]), cy = 0.5 * (ib[1] + ib[4]);
            kids[(cx >= mx ? 1 : 0) | (cy >= my ? 2 : 0)].items.push_back(i);
        }
        for (int q = 3; q >= 0; --q) stack.push_back(std::move(kids[q]));
    }
    std::sort(leaves.begin(), leaves.end(), [](const Node& a, const Node& b) {
        return std::tie(a.level, a.y, a.x) < std::tie(b.level, b.y, b.x);
    });
    // Encode tiles on both cores; results stay in leaf order (deterministic).
    struct Encoded {
        Result<std::vector<std::uint8_t>> blob;
        std::uint32_t tris = 0;
    };
    std::vector<Encoded> encoded(leaves.size());
    parallelFor(leaves.size(), resolveThreads(s.threads), [&](std::size_t k) {
        std::vector<const ItemMesh*> ptrs;
        for (auto i : leaves[k].items) ptrs.push_back(&items[i]);
        encoded[k].blob = encodeGlb(ptrs, s.quantizationBits, encoded[k].tris);
    });
    for (std::size_t k = 0; k < leaves.size(); ++k) {
        Encoded& e = encoded[k];
        if (!e.blob) return tl::unexpected(e.blob.error());
        const Node& n = leaves[k];
        pack::TileEntry t;
        t.loa = loa;
        t.level = n.level;
        t.x = n.x;
        t.y = n.y;
        const float inf = std::numeric_limits<float>::infinity();
        t.boundsM = {inf, inf, inf, -inf, -inf, -inf};
        for (auto i : n.items)
            for (int a = 0; a < 3; ++a)
                t.boundsM[a] = std::min(t.boundsM[a], items[i].boundsM[a]),
                t.boundsM[a + 3] = std::max(t.boundsM[a + 3], items[i].boundsM[a + 3]);
        t.triangleCount = e.tris;
        out.entries.push_back(t);
        out.blobs.push_back(std::move(*e.blob));
    }
    return {};
}

} // namespace loamap::prep
