// SPDX-License-Identifier: MIT
// The glTF 2.0 container of a tile (tinygltf writes it), whatever the mesh codec.
#include "tiles/codec/MeshEncoders.h"

#include <loamap/pack/Format.h>

#include <tiny_gltf.h>

#include <sstream>

namespace loamap::prep {

namespace {

Result<std::vector<std::uint8_t>> serialize(tinygltf::Model &model) {
    std::ostringstream out;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, out, false, true))
        return fail(ErrorCode::Internal, "tinygltf could not write the tile");
    const std::string s = out.str();
    return std::vector<std::uint8_t>(s.begin(), s.end());
}

} // namespace

Result<std::vector<std::uint8_t>> writeTileGlb(const EncodedMesh &mesh) {
    if (mesh.completeGlb) return mesh.bytes;
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "loamap-pack";
    tinygltf::Buffer buffer;
    buffer.data = mesh.bytes;
    while (buffer.data.size() % 4)
        buffer.data.push_back(0);
    model.buffers.push_back(buffer);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = 0;
    view.byteLength = mesh.bytes.size();
    model.bufferViews.push_back(view);
    if (mesh.extension == pack::kCodecPrismExtension) {
        // Rings and heights, not triangles: no accessors (loamap-inspect --extract writes the
        // extruded triangles as plain glTF).
        tinygltf::Primitive prim;
        prim.mode = TINYGLTF_MODE_TRIANGLES;
        prim.extensions[mesh.extension] =
            tinygltf::Value(tinygltf::Value::Object{{"bufferView", tinygltf::Value(0)}});
        tinygltf::Mesh gm;
        gm.primitives.push_back(prim);
        model.meshes.push_back(gm);
        model.extensionsUsed = {mesh.extension};
        model.extensionsRequired = {mesh.extension};
        return serialize(model);
    }
    auto accessor = [&](int type, int componentType, std::size_t count) {
        tinygltf::Accessor a;
        a.bufferView = -1; // data lives in the compressed stream
        a.type = type;
        a.componentType = componentType;
        a.count = count;
        model.accessors.push_back(a);
        return int(model.accessors.size() - 1);
    };
    const int aPos = accessor(TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, mesh.points);
    model.accessors[std::size_t(aPos)].minValues = {mesh.minM[0], mesh.minM[1], mesh.minM[2]};
    model.accessors[std::size_t(aPos)].maxValues = {mesh.maxM[0], mesh.maxM[1], mesh.maxM[2]};
    const int aNrm = accessor(TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, mesh.points);
    const int aFid = accessor(TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_FLOAT, mesh.points);
    const int aIdx = accessor(TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                              std::size_t(mesh.triangles) * 3);
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.indices = aIdx;
    prim.attributes = {{pack::kAttrPositionName, aPos},
                       {pack::kAttrNormalName, aNrm},
                       {pack::kAttrFeatureIdName, aFid}};
    tinygltf::Value::Object ids;
    for (const auto &[name, id] : mesh.attributeIds)
        ids[name] = tinygltf::Value(id);
    tinygltf::Value::Object ext{{"bufferView", tinygltf::Value(0)},
                                {"attributes", tinygltf::Value(ids)}};
    prim.extensions[mesh.extension] = tinygltf::Value(ext);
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
    model.extensionsUsed = {mesh.extension};
    model.extensionsRequired = {mesh.extension};
    return serialize(model);
}

} // namespace loamap::prep
