// SPDX-License-Identifier: MIT
// EXT_meshopt_compression (meshoptimizer 0.18, Debian's libmeshoptimizer-dev) with
// KHR_mesh_quantization: positions as int16 on the tile's box (the node matrix dequantizes),
// normals as normalized int8, feature ids as float, indices through the triangle codec.
// Encoder versions are pinned to what the extension and every decoder read: vertex codec 0,
// index codec 1.
#include "tiles/codec/MeshEncoders.h"

#include <loamap/pack/Format.h>
#include <loamap/pack/Glb.h>

#include <algorithm>
#include <cmath>
#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

namespace loamap::prep {

Result<EncodedMesh> encodeMeshopt(const TileGeometry &g, int /*quantizationBits*/) {
    const std::size_t n = g.positions.size();
    if (n == 0 || g.indices.empty() || g.indices.size() % 3 != 0)
        return fail(ErrorCode::InvalidArgument, "meshopt: empty or malformed tile");
    // Vertex cache and fetch order first: the codecs compress ordered data far better.
    std::vector<std::uint32_t> indices(g.indices.size()), remap(n);
    meshopt_optimizeVertexCache(indices.data(), g.indices.data(), g.indices.size(), n);
    const std::size_t used =
        meshopt_optimizeVertexFetchRemap(remap.data(), indices.data(), indices.size(), n);
    meshopt_remapIndexBuffer(indices.data(), indices.data(), indices.size(), remap.data());
    std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const glm::vec3 &p : g.positions)
        for (int a = 0; a < 3; ++a)
            lo[a] = std::min(lo[a], double(p[a])), hi[a] = std::max(hi[a], double(p[a]));
    std::array<double, 3> scale{};
    for (int a = 0; a < 3; ++a)
        scale[a] = std::max(hi[a] - lo[a], 1e-6) / 65535.0;
    std::vector<std::int16_t> pos(used * 4, 0);
    std::vector<std::int8_t> nrm(used * 4, 0);
    std::vector<float> ids(used, 0.0f);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t k = remap[i];
        if (k == ~0u) continue; // unreferenced
        for (int a = 0; a < 3; ++a) {
            const double q = std::round((double(g.positions[i][a]) - lo[a]) / scale[a]) - 32768.0;
            pos[k * 4 + std::size_t(a)] = std::int16_t(std::clamp(q, -32768.0, 32767.0));
            nrm[k * 4 + std::size_t(a)] =
                std::int8_t(std::lround(std::clamp(g.normals[i][a], -1.0f, 1.0f) * 127.0f));
        }
        ids[k] = g.featureIds[i];
    }
    meshopt_encodeVertexVersion(0);
    meshopt_encodeIndexVersion(1);
    std::vector<std::uint8_t> bin;
    nlohmann::json views = nlohmann::json::array();
    std::size_t plainOffset = 0;
    auto stream = [&](const void *data, std::size_t count, std::size_t stride, bool triangles) {
        std::vector<std::uint8_t> out(triangles ? meshopt_encodeIndexBufferBound(count, used)
                                                : meshopt_encodeVertexBufferBound(count, stride));
        const std::size_t size =
            triangles ? meshopt_encodeIndexBuffer(out.data(), out.size(),
                                                  static_cast<const unsigned *>(data), count)
                      : meshopt_encodeVertexBuffer(out.data(), out.size(), data, count, stride);
        const std::size_t at = bin.size();
        bin.insert(bin.end(), out.begin(), out.begin() + long(size));
        while (bin.size() % 4)
            bin.push_back(0);
        nlohmann::json ext = {
            {"buffer", 0},        {"byteOffset", at},
            {"byteLength", size}, {"byteStride", stride},
            {"count", count},     {"mode", triangles ? "TRIANGLES" : "ATTRIBUTES"}};
        nlohmann::json view = {{"buffer", 1},
                               {"byteOffset", plainOffset},
                               {"byteLength", count * stride},
                               {"target", triangles ? 34963 : 34962},
                               {"extensions", {{pack::kCodecMeshoptExtension, ext}}}};
        if (!triangles) view["byteStride"] = stride;
        plainOffset += count * stride;
        views.push_back(view);
        return int(views.size() - 1);
    };
    stream(pos.data(), used, 8, false);
    stream(nrm.data(), used, 4, false);
    stream(ids.data(), used, 4, false);
    stream(indices.data(), indices.size(), 4, true);
    // Node: ENU z-up to glTF y-up, (x, y, z) -> (x, z, -y), after the dequantization
    // p = lo + (q + 32768) * scale. Column-major.
    std::array<double, 3> t{};
    for (int a = 0; a < 3; ++a)
        t[a] = lo[a] + 32768.0 * scale[a];
    const std::vector<double> matrix = {scale[0], 0,        0, 0, 0,    0,    -scale[1], 0,
                                        0,        scale[2], 0, 0, t[0], t[2], -t[1],     1};
    std::array<int, 3> qmin{32767, 32767, 32767}, qmax{-32768, -32768, -32768};
    for (std::size_t k = 0; k < used; ++k)
        for (int a = 0; a < 3; ++a)
            qmin[a] = std::min<int>(qmin[a], pos[k * 4 + std::size_t(a)]),
            qmax[a] = std::max<int>(qmax[a], pos[k * 4 + std::size_t(a)]);
    const nlohmann::json doc = {
        {"asset", {{"version", "2.0"}, {"generator", "loamap-pack"}}},
        {"extensionsUsed", {pack::kCodecMeshoptExtension, "KHR_mesh_quantization"}},
        {"extensionsRequired", {pack::kCodecMeshoptExtension, "KHR_mesh_quantization"}},
        {"scene", 0},
        {"scenes", {{{"nodes", {0}}}}},
        {"nodes", {{{"mesh", 0}, {"matrix", matrix}}}},
        {"meshes",
         {{{"primitives",
            {{{"attributes",
               {{pack::kAttrPositionName, 0},
                {pack::kAttrNormalName, 1},
                {pack::kAttrFeatureIdName, 2}}},
              {"indices", 3},
              {"mode", 4}}}}}}},
        {"accessors",
         {{{"bufferView", 0},
           {"componentType", 5122},
           {"count", used},
           {"type", "VEC3"},
           {"min", qmin},
           {"max", qmax}},
          {{"bufferView", 1},
           {"componentType", 5120},
           {"normalized", true},
           {"count", used},
           {"type", "VEC3"}},
          {{"bufferView", 2}, {"componentType", 5126}, {"count", used}, {"type", "SCALAR"}},
          {{"bufferView", 3},
           {"componentType", 5125},
           {"count", indices.size()},
           {"type", "SCALAR"}}}},
        {"bufferViews", views},
        {"buffers",
         {{{"byteLength", bin.size()}},
          {{"byteLength", plainOffset},
           {"extensions", {{pack::kCodecMeshoptExtension, {{"fallback", true}}}}}}}}};
    EncodedMesh out;
    out.extension = pack::kCodecMeshoptExtension;
    out.bytes = pack::writeGlb(doc.dump(), bin);
    out.completeGlb = true;
    out.points = std::uint32_t(used);
    out.triangles = std::uint32_t(indices.size() / 3);
    return out;
}

} // namespace loamap::prep
