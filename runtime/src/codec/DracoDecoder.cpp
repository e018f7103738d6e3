// SPDX-License-Identifier: MIT
// KHR_draco_mesh_compression: the design card's codec.
#include "MeshCodecs.h"

#include <loamap/pack/Format.h>

#include <draco/compression/decode.h>

#include <cmath>

namespace loamap {

namespace {

template <int N>
bool readAttribute(const draco::Mesh &mesh, long long uniqueId,
                   std::vector<glm::vec<N, float>> &out) {
    const draco::PointAttribute *a =
        mesh.GetAttributeByUniqueId(static_cast<std::uint32_t>(uniqueId));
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

Result<TileMesh> decodeDraco(const GlbPrimitive &glb, const nlohmann::json &ext,
                             const TileDecode &) { // meshes: no far versions
    auto dracoBytes = bufferViewBytes(glb, intMember(ext, "bufferView"));
    if (!dracoBytes) return fail(ErrorCode::BadFormat, "Draco " + dracoBytes.error().message);
    auto attrs = ext.find("attributes");
    if (attrs == ext.end() || !attrs->is_object())
        return fail(ErrorCode::BadFormat, "Draco extension lacks attributes");
    const long long posId = intMember(*attrs, pack::kAttrPositionName),
                    nrmId = intMember(*attrs, pack::kAttrNormalName),
                    fidId = intMember(*attrs, pack::kAttrFeatureIdName);
    if (posId < 0 || nrmId < 0 || fidId < 0)
        return fail(ErrorCode::BadFormat,
                    "Draco extension lacks POSITION, NORMAL or _FEATURE_ID_0");

    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char *>(dracoBytes->data()), dracoBytes->size());
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok())
        return fail(ErrorCode::BadFormat, std::string("Draco: ") + decoded.status().error_msg());
    const draco::Mesh &mesh = *decoded.value();
    if (mesh.num_points() > (1u << 26) || mesh.num_faces() > (1u << 26))
        return fail(ErrorCode::BadFormat, "Draco mesh is implausibly large");

    TileMesh out;
    std::vector<glm::vec<1, float>> ids;
    if (!readAttribute<3>(mesh, posId, out.positions) ||
        !readAttribute<3>(mesh, nrmId, out.normals) || !readAttribute<1>(mesh, fidId, ids))
        return fail(ErrorCode::BadFormat, "Draco attribute missing, mis-sized or not finite");
    out.featureIds.resize(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const float f = ids[i].x;
        if (f < 0.0f || f >= float(pack::kMaxFeatures))
            return fail(ErrorCode::BadFormat, "feature id out of the 24-bit range");
        out.featureIds[i] = static_cast<std::uint32_t>(std::lround(f));
    }
    out.indices.reserve(std::size_t(mesh.num_faces()) * 3);
    for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f)
        for (int c = 0; c < 3; ++c)
            out.indices.push_back(mesh.face(f)[c].value());
    for (std::uint32_t i : out.indices)
        if (i >= out.positions.size())
            return fail(ErrorCode::BadFormat, "triangle index out of range");
    return out;
}

} // namespace loamap
