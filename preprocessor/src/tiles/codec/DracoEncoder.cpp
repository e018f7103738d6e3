// SPDX-License-Identifier: MIT
// KHR_draco_mesh_compression, the design card's codec.
#include "tiles/codec/MeshEncoders.h"

#include <loamap/pack/Format.h>

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

#include <algorithm>
#include <limits>

namespace loamap::prep {

Result<EncodedMesh> encodeDraco(const TileGeometry &g, int quantizationBits) {
    const auto points = static_cast<std::uint32_t>(g.positions.size());
    draco::Mesh mesh;
    mesh.set_num_points(points);
    auto addAttr = [&](draco::GeometryAttribute::Type type, int comps) {
        draco::GeometryAttribute a;
        a.Init(type, nullptr, static_cast<std::int8_t>(comps), draco::DT_FLOAT32, false,
               sizeof(float) * comps, 0);
        return mesh.AddAttribute(a, true, points);
    };
    const int pos = addAttr(draco::GeometryAttribute::POSITION, 3);
    const int nrm = addAttr(draco::GeometryAttribute::NORMAL, 3);
    const int fid = addAttr(draco::GeometryAttribute::GENERIC, 1);
    for (std::uint32_t i = 0; i < points; ++i) {
        const draco::AttributeValueIndex v(i);
        mesh.attribute(pos)->SetAttributeValue(v, &g.positions[i][0]);
        mesh.attribute(nrm)->SetAttributeValue(v, &g.normals[i][0]);
        mesh.attribute(fid)->SetAttributeValue(v, &g.featureIds[i]);
    }
    for (std::size_t t = 0; t + 2 < g.indices.size(); t += 3) {
        draco::Mesh::Face f;
        for (int c = 0; c < 3; ++c)
            f[c] = draco::PointIndex(g.indices[t + std::size_t(c)]);
        mesh.AddFace(f);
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
    const draco::Mesh &dm = *decoded.value();
    EncodedMesh out;
    out.minM.fill(std::numeric_limits<double>::infinity());
    out.maxM.fill(-std::numeric_limits<double>::infinity());
    const draco::PointAttribute *dpos = dm.GetNamedAttribute(draco::GeometryAttribute::POSITION);
    for (draco::PointIndex i(0); i < dm.num_points(); ++i) {
        float v[3];
        dpos->ConvertValue<float, 3>(dpos->mapped_index(i), v);
        for (std::size_t c = 0; c < 3; ++c)
            out.minM[c] = std::min(out.minM[c], double(v[c])),
            out.maxM[c] = std::max(out.maxM[c], double(v[c]));
    }
    out.points = dm.num_points();
    out.triangles = dm.num_faces();
    out.bytes.assign(encoded.data(), encoded.data() + encoded.size());
    out.extension = pack::kCodecDracoExtension;
    out.attributeIds = {{pack::kAttrPositionName, int(mesh.attribute(pos)->unique_id())},
                        {pack::kAttrNormalName, int(mesh.attribute(nrm)->unique_id())},
                        {pack::kAttrFeatureIdName, int(mesh.attribute(fid)->unique_id())}};
    return out;
}

} // namespace loamap::prep
