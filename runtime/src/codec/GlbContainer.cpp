// SPDX-License-Identifier: MIT
#include "GlbContainer.h"

#include <loamap/pack/Glb.h>

#include <cstring>

namespace loamap {

namespace {

std::uint32_t u32(const std::uint8_t *p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

} // namespace

long long intMember(const nlohmann::json &obj, const char *key) {
    if (!obj.is_object()) return -1;
    auto it = obj.find(key);
    if (it == obj.end() || !it->is_number_integer()) return -1;
    const long long v = it->get<long long>();
    return v < 0 ? -1 : v;
}

Result<GlbPrimitive> parseGlb(std::span<const std::uint8_t> glb) {
    if (glb.size() < 20 || u32(glb.data()) != pack::kGlbMagic ||
        u32(glb.data() + 4) != pack::kGlbVersion)
        return fail(ErrorCode::BadFormat, "tile is not a glTF 2.0 binary");
    if (u32(glb.data() + 8) != glb.size())
        return fail(ErrorCode::BadFormat, "tile glTF length does not match its size");
    std::span<const std::uint8_t> json;
    GlbPrimitive out;
    for (std::size_t at = 12; at < glb.size();) {
        if (glb.size() - at < 8)
            return fail(ErrorCode::BadFormat, "tile glTF chunk header truncated");
        const std::uint32_t length = u32(glb.data() + at), type = u32(glb.data() + at + 4);
        at += 8;
        if (length > glb.size() - at)
            return fail(ErrorCode::BadFormat, "tile glTF chunk runs past the end");
        if (type == pack::kGlbChunkJson && json.empty())
            json = glb.subspan(at, length);
        else if (type == pack::kGlbChunkBin && out.binary.empty())
            out.binary = glb.subspan(at, length);
        at += length;
    }
    if (json.empty()) return fail(ErrorCode::BadFormat, "tile glTF has no JSON chunk");
    out.document = nlohmann::json::parse(json.begin(), json.end(), nullptr, false);
    const nlohmann::json &doc = out.document;
    if (doc.is_discarded() || !doc.is_object())
        return fail(ErrorCode::BadFormat, "tile glTF JSON does not parse");
    const auto meshes = doc.find("meshes");
    if (meshes == doc.end() || !meshes->is_array() || meshes->size() != 1)
        return fail(ErrorCode::BadFormat, "tile must hold exactly one mesh");
    const auto &mesh0 = (*meshes)[0];
    const auto prims = mesh0.is_object() ? mesh0.find("primitives") : mesh0.end();
    if (!mesh0.is_object() || prims == mesh0.end() || !prims->is_array() || prims->size() != 1)
        return fail(ErrorCode::BadFormat, "tile must hold exactly one mesh primitive");
    if (!(*prims)[0].is_object())
        return fail(ErrorCode::BadFormat, "tile mesh primitive is not an object");
    out.primitive = &(*prims)[0];
    return out;
}

Result<std::span<const std::uint8_t>> bufferViewBytes(const GlbPrimitive &glb, long long index) {
    const auto views = glb.document.find("bufferViews");
    if (index < 0 || views == glb.document.end() || !views->is_array() ||
        std::size_t(index) >= views->size())
        return fail(ErrorCode::BadFormat, "bufferView index out of range");
    const auto &view = (*views)[std::size_t(index)];
    const long long bufferIndex = intMember(view, "buffer"), length = intMember(view, "byteLength");
    long long offset = intMember(view, "byteOffset");
    if (offset < 0) offset = 0; // byteOffset defaults to 0
    if (bufferIndex != 0 || length < 0)
        return fail(ErrorCode::BadFormat, "bufferView must use the GLB buffer");
    if (std::size_t(offset) > glb.binary.size() ||
        std::size_t(length) > glb.binary.size() - std::size_t(offset))
        return fail(ErrorCode::BadFormat, "bufferView lies outside the binary chunk");
    return glb.binary.subspan(std::size_t(offset), std::size_t(length));
}

} // namespace loamap
