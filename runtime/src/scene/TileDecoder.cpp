// SPDX-License-Identifier: MIT
#include <loamap/TileMesh.h>

#include <draco/compression/decode.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>

namespace loamap {

namespace {

// GLB container (glTF 2.0 binary): 12-byte header, then chunks (length, type, data). We parse
// it and the JSON ourselves, with nlohmann::json (the header-only parser tinygltf itself
// uses): tinygltf's loader crashed on fuzzed JSON (found by tests/fuzz), and a tile needs only
// a handful of fields.
constexpr std::uint32_t kGlbMagic = 0x46546C67; // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;
constexpr std::uint32_t kChunkBin = 0x004E4942;

std::uint32_t u32(const std::uint8_t* p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

// Non-negative integer member of a JSON object, or -1.
long long intMember(const nlohmann::json& obj, const char* key) {
    if (!obj.is_object()) return -1;
    auto it = obj.find(key);
    if (it == obj.end() || !it->is_number_integer()) return -1;
    const long long v = it->get<long long>();
    return v < 0 ? -1 : v;
}

template <int N>
bool readAttribute(const draco::Mesh& mesh, long long uniqueId, std::vector<glm::vec<N, float>>& out) {
    const draco::PointAttribute* a = mesh.GetAttributeByUniqueId(static_cast<std::uint32_t>(uniqueId));
    if (uniqueId > 0xFFFF || !a || a->num_components() != N) return false;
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
    if (glb.size() < 20 || u32(glb.data()) != kGlbMagic || u32(glb.data() + 4) != 2)
        return fail(ErrorCode::BadFormat, "tile is not a glTF 2.0 binary");
    if (u32(glb.data() + 8) != glb.size()) return fail(ErrorCode::BadFormat, "tile glTF length does not match its size");
    std::span<const std::uint8_t> json, bin;
    for (std::size_t at = 12; at < glb.size();) {
        if (glb.size() - at < 8) return fail(ErrorCode::BadFormat, "tile glTF chunk header truncated");
        const std::uint32_t length = u32(glb.data() + at), type = u32(glb.data() + at + 4);
        at += 8;
        if (length > glb.size() - at) return fail(ErrorCode::BadFormat, "tile glTF chunk runs past the end");
        if (type == kChunkJson && json.empty()) json = glb.subspan(at, length);
        else if (type == kChunkBin && bin.empty()) bin = glb.subspan(at, length);
        at += length;
    }
    if (json.empty()) return fail(ErrorCode::BadFormat, "tile glTF has no JSON chunk");
    const nlohmann::json doc = nlohmann::json::parse(json.begin(), json.end(), nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) return fail(ErrorCode::BadFormat, "tile glTF JSON does not parse");
    const auto meshes = doc.find("meshes");
    if (meshes == doc.end() || !meshes->is_array() || meshes->size() != 1)
        return fail(ErrorCode::BadFormat, "tile must hold exactly one mesh");
    const auto& mesh0 = (*meshes)[0];
    const auto prims = mesh0.is_object() ? mesh0.find("primitives") : mesh0.end();
    if (!mesh0.is_object() || prims == mesh0.end() || !prims->is_array() || prims->size() != 1)
        return fail(ErrorCode::BadFormat, "tile must hold exactly one mesh primitive");
    const auto& prim = (*prims)[0];
    const nlohmann::json* ext = nullptr;
    if (prim.is_object())
        if (auto e = prim.find("extensions"); e != prim.end() && e->is_object())
            if (auto d = e->find("KHR_draco_mesh_compression"); d != e->end() && d->is_object()) ext = &*d;
    if (!ext) return fail(ErrorCode::BadFormat, "tile primitive is not Draco-compressed");
    const long long viewIndex = intMember(*ext, "bufferView");
    const auto views = doc.find("bufferViews");
    if (viewIndex < 0 || views == doc.end() || !views->is_array() || std::size_t(viewIndex) >= views->size())
        return fail(ErrorCode::BadFormat, "Draco bufferView index out of range");
    const auto& view = (*views)[std::size_t(viewIndex)];
    const long long bufferIndex = intMember(view, "buffer"), length = intMember(view, "byteLength");
    long long offset = intMember(view, "byteOffset");
    if (offset < 0) offset = 0; // byteOffset defaults to 0
    if (bufferIndex != 0 || length < 0) return fail(ErrorCode::BadFormat, "Draco bufferView must use the GLB buffer");
    if (std::size_t(offset) > bin.size() || std::size_t(length) > bin.size() - std::size_t(offset))
        return fail(ErrorCode::BadFormat, "Draco bufferView lies outside the binary chunk");
    auto attrs = ext->find("attributes");
    if (attrs == ext->end() || !attrs->is_object()) return fail(ErrorCode::BadFormat, "Draco extension lacks attributes");
    const long long posId = intMember(*attrs, "POSITION"), nrmId = intMember(*attrs, "NORMAL"),
                    fidId = intMember(*attrs, "_FEATURE_ID_0");
    if (posId < 0 || nrmId < 0 || fidId < 0)
        return fail(ErrorCode::BadFormat, "Draco extension lacks POSITION, NORMAL or _FEATURE_ID_0");
    const auto dracoBytes = bin.subspan(std::size_t(offset), std::size_t(length));

    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(dracoBytes.data()), dracoBytes.size());
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) return fail(ErrorCode::BadFormat, std::string("Draco: ") + decoded.status().error_msg());
    const draco::Mesh& mesh = *decoded.value();
    if (mesh.num_points() > (1u << 26) || mesh.num_faces() > (1u << 26))
        return fail(ErrorCode::BadFormat, "Draco mesh is implausibly large");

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
