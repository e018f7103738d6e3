// SPDX-License-Identifier: MIT
// EXT_meshopt_compression + KHR_mesh_quantization tiles (layout: MeshoptEncoder.cpp in the
// preprocessor): int16 positions dequantized by the node matrix, int8 normals, float feature
// ids, 32-bit indices. Only that layout is accepted; every count, stride and range is checked
// before meshoptimizer's decoders (safe on untrusted bytes) run.
#include "MeshCodecs.h"

#include <loamap/pack/Format.h>

#include <cmath>
#include <cstring>
#include <meshoptimizer.h>

namespace loamap {

namespace {

struct Stream {
    std::vector<std::uint8_t> bytes;
    std::size_t count = 0;
};

Result<Stream> decodeView(const GlbPrimitive &glb, long long accessor, int componentType,
                          std::size_t stride, bool triangles) {
    const auto &doc = glb.document;
    const auto accessors = doc.find("accessors"), views = doc.find("bufferViews");
    if (accessors == doc.end() || !accessors->is_array() || accessor < 0 ||
        std::size_t(accessor) >= accessors->size() || views == doc.end() || !views->is_array())
        return fail(ErrorCode::BadFormat, "meshopt accessor out of range");
    const auto &a = (*accessors)[std::size_t(accessor)];
    const long long view = intMember(a, "bufferView"), count = intMember(a, "count");
    if (intMember(a, "componentType") != componentType || count <= 0 || count > (1 << 26) ||
        view < 0 || std::size_t(view) >= views->size())
        return fail(ErrorCode::BadFormat, "meshopt accessor has an unexpected layout");
    const auto &v = (*views)[std::size_t(view)];
    const auto vext = v.is_object() ? v.find("extensions") : v.end();
    if (vext == v.end() || !vext->is_object() || !vext->contains(pack::kCodecMeshoptExtension))
        return fail(ErrorCode::BadFormat, "meshopt buffer view lacks its extension");
    const auto &e = (*vext)[pack::kCodecMeshoptExtension];
    const long long offset = std::max(0LL, intMember(e, "byteOffset")),
                    length = intMember(e, "byteLength");
    if (intMember(e, "buffer") != 0 || intMember(e, "byteStride") != (long long)stride ||
        intMember(e, "count") != count || length < 0 || std::size_t(offset) > glb.binary.size() ||
        std::size_t(length) > glb.binary.size() - std::size_t(offset))
        return fail(ErrorCode::BadFormat, "meshopt stream lies outside the binary chunk");
    const auto mode = e.find("mode");
    if (mode == e.end() || !mode->is_string() ||
        mode->get<std::string>() != (triangles ? "TRIANGLES" : "ATTRIBUTES"))
        return fail(ErrorCode::BadFormat, "meshopt stream mode is not the expected one");
    Stream s;
    s.count = std::size_t(count);
    s.bytes.resize(s.count * stride);
    const unsigned char *src = glb.binary.data() + offset;
    const int rc =
        triangles
            ? meshopt_decodeIndexBuffer(s.bytes.data(), s.count, stride, src, std::size_t(length))
            : meshopt_decodeVertexBuffer(s.bytes.data(), s.count, stride, src, std::size_t(length));
    if (rc != 0) return fail(ErrorCode::BadFormat, "meshopt stream does not decode");
    return s;
}

} // namespace

Result<TileMesh> decodeMeshopt(const GlbPrimitive &glb) {
    const auto attrs = glb.primitive->find("attributes");
    if (attrs == glb.primitive->end() || !attrs->is_object())
        return fail(ErrorCode::BadFormat, "meshopt primitive lacks attributes");
    auto pos = decodeView(glb, intMember(*attrs, pack::kAttrPositionName), 5122, 8, false);
    auto nrm = decodeView(glb, intMember(*attrs, pack::kAttrNormalName), 5120, 4, false);
    auto fid = decodeView(glb, intMember(*attrs, pack::kAttrFeatureIdName), 5126, 4, false);
    auto idx = decodeView(glb, intMember(*glb.primitive, "indices"), 5125, 4, true);
    for (const auto *r : {&pos, &nrm, &fid, &idx})
        if (!*r) return tl::unexpected(r->error());
    const std::size_t n = pos->count;
    if (nrm->count != n || fid->count != n || idx->count % 3 != 0)
        return fail(ErrorCode::BadFormat, "meshopt streams disagree on the vertex count");
    // Node 0's matrix: glTF y-up after dequantization; ENU = (X, -Z, Y) of its result.
    const auto nodes = glb.document.find("nodes");
    if (nodes == glb.document.end() || !nodes->is_array() || nodes->empty())
        return fail(ErrorCode::BadFormat, "meshopt tile lacks its node");
    const auto matrix = (*nodes)[0].is_object() ? (*nodes)[0].find("matrix") : nodes->end();
    if (matrix == (*nodes)[0].end() || !matrix->is_array() || matrix->size() != 16)
        return fail(ErrorCode::BadFormat, "meshopt tile node lacks its matrix");
    double m[16];
    for (int i = 0; i < 16; ++i) {
        const auto &x = (*matrix)[std::size_t(i)];
        if (!x.is_number() || !std::isfinite(x.get<double>()))
            return fail(ErrorCode::BadFormat, "meshopt tile node matrix is not finite");
        m[i] = x.get<double>();
    }
    TileMesh out;
    out.positions.resize(n);
    out.normals.resize(n);
    out.featureIds.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        std::int16_t q[4];
        std::int8_t c[4];
        float id;
        std::memcpy(q, pos->bytes.data() + i * 8, 8);
        std::memcpy(c, nrm->bytes.data() + i * 4, 4);
        std::memcpy(&id, fid->bytes.data() + i * 4, 4);
        double g[3];
        for (int r = 0; r < 3; ++r)
            g[r] = m[r] * q[0] + m[4 + r] * q[1] + m[8 + r] * q[2] + m[12 + r];
        out.positions[i] = glm::vec3(float(g[0]), float(-g[2]), float(g[1]));
        const glm::vec3 nv{float(c[0]), float(c[1]), float(c[2])};
        const float len = std::sqrt(glm::dot(nv, nv));
        out.normals[i] = len > 0.0f ? nv / len : glm::vec3(0, 0, 1);
        if (!(id >= 0.0f && id < float(pack::kMaxFeatures)))
            return fail(ErrorCode::BadFormat, "feature id out of the 24-bit range");
        out.featureIds[i] = std::uint32_t(std::lround(id));
    }
    out.indices.resize(idx->count);
    std::memcpy(out.indices.data(), idx->bytes.data(), idx->count * 4);
    for (std::uint32_t i : out.indices)
        if (i >= n) return fail(ErrorCode::BadFormat, "triangle index out of range");
    return out;
}

} // namespace loamap
