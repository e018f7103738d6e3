// SPDX-License-Identifier: MIT
#include <loamap/TileMesh.h>

#include <draco/compression/decode.h>
#include <tiny_gltf.h>

#include <cmath>

namespace loamap {

namespace {

int intMember(const tinygltf::Value& obj, const char* key) {
    if (!obj.IsObject() || !obj.Has(key)) return -1;
    const tinygltf::Value& v = obj.Get(key);
    return v.IsInt() ? v.Get<int>() : (v.IsNumber() ? int(v.Get<double>()) : -1);
}

template <int N>
bool readAttribute(const draco::Mesh& mesh, int uniqueId, std::vector<glm::vec<N, float>>& out) {
    const draco::PointAttribute* a = mesh.GetAttributeByUniqueId(static_cast<std::uint32_t>(uniqueId));
    if (!a || a->num_components() != N) return false;
    out.resize(mesh.num_points());
    for (draco::PointIndex i(0); i < mesh.num_points(); ++i) {
        float v[N];
        if (!a->ConvertValue<float, N>(a->mapped_index(i), v)) return false;
        for (int c = 0; c < N; ++c) {
            if (!std::isfinite(v[c])) return false;
            out[i.value()][c] = v[c];
        }
    }
    return true;
}

} // namespace

Result<TileMesh> decodeTile(std::span<const std::uint8_t> glb) {
    tinygltf::TinyGLTF loader;
    // Tiles carry no images; refuse to touch the file system for them.
    loader.SetImageLoader([](tinygltf::Image*, const int, std::string*, std::string*, int, int,
                             const unsigned char*, int, void*) { return false; },
                          nullptr);
    tinygltf::Model model;
    std::string err, warn;
    if (glb.size() < 20 || glb.size() > 0x7FFFFFFF)
        return fail(ErrorCode::BadFormat, "tile is not a glTF binary (size)");
    if (!loader.LoadBinaryFromMemory(&model, &err, &warn, glb.data(), static_cast<unsigned>(glb.size())))
        return fail(ErrorCode::BadFormat, "tile glTF: " + err);
    if (model.meshes.size() != 1 || model.meshes[0].primitives.size() != 1)
        return fail(ErrorCode::BadFormat, "tile must hold exactly one mesh primitive");
    const tinygltf::Primitive& prim = model.meshes[0].primitives[0];
    auto ext = prim.extensions.find("KHR_draco_mesh_compression");
    if (ext == prim.extensions.end()) return fail(ErrorCode::BadFormat, "tile primitive is not Draco-compressed");
    const int viewIndex = intMember(ext->second, "bufferView");
    if (viewIndex < 0 || std::size_t(viewIndex) >= model.bufferViews.size())
        return fail(ErrorCode::BadFormat, "Draco bufferView index out of range");
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(viewIndex)];
    if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size())
        return fail(ErrorCode::BadFormat, "bufferView refers to a missing buffer");
    const auto& data = model.buffers[std::size_t(view.buffer)].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
        return fail(ErrorCode::BadFormat, "Draco bufferView lies outside its buffer");
    if (!ext->second.Has("attributes")) return fail(ErrorCode::BadFormat, "Draco extension lacks attributes");
    const tinygltf::Value& attrs = ext->second.Get("attributes");
    const int posId = intMember(attrs, "POSITION"), nrmId = intMember(attrs, "NORMAL"),
              fidId = intMember(attrs, "_FEATURE_ID_0");
    if (posId < 0 || nrmId < 0 || fidId < 0)
        return fail(ErrorCode::BadFormat, "Draco extension lacks POSITION, NORMAL or _FEATURE_ID_0");

    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(data.data() + view.byteOffset), view.byteLength);
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) return fail(ErrorCode::BadFormat, std::string("Draco: ") + decoded.status().error_msg());
    const draco::Mesh& mesh = *decoded.value();

    TileMesh out;
    std::vector<glm::vec<1, float>> ids;
    if (!readAttribute<3>(mesh, posId, out.positions) || !readAttribute<3>(mesh, nrmId, out.normals) ||
        !readAttribute<1>(mesh, fidId, ids))
        return fail(ErrorCode::BadFormat, "Draco attribute missing, mis-sized or not finite");
    out.featureIds.resize(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const float f = ids[i].x;
        if (f < 0.0f || f >= 16777216.0f) return fail(ErrorCode::BadFormat, "feature id out of the 24-bit range");
        out.featureIds[i] = static_cast<std::uint32_t>(std::lround(f));
    }
    out.indices.reserve(std::size_t(mesh.num_faces()) * 3);
    for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f)
        for (int c = 0; c < 3; ++c) out.indices.push_back(mesh.face(f)[c].value());
    for (std::uint32_t i : out.indices)
        if (i >= out.positions.size()) return fail(ErrorCode::BadFormat, "triangle index out of range");
    return out;
}

} // namespace loamap
