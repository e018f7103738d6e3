// SPDX-License-Identifier: MIT
// The glTF 2.0 container of a tile, whatever the mesh codec: the document (nlohmann-json, keys
// in sorted order) in the GLB that pack/Glb.h writes.
#include "tiles/codec/MeshEncoders.h"

#include <loamap/pack/Format.h>
#include <loamap/pack/Glb.h>

#include <nlohmann/json.hpp>

namespace loamap::prep {

Result<std::vector<std::uint8_t>> writeTileGlb(const EncodedMesh &mesh) {
    if (mesh.completeGlb) return mesh.bytes;
    using nlohmann::json;
    std::vector<std::uint8_t> bin = mesh.bytes;
    while (bin.size() % 4)
        bin.push_back(0);
    json doc = json::object();
    doc["asset"] = {{"generator", "loamap-pack"}, {"version", "2.0"}};
    doc["buffers"] = json::array({json{{"byteLength", bin.size()}}});
    doc["bufferViews"] = json::array({json{{"buffer", 0}, {"byteLength", mesh.bytes.size()}}});
    doc["extensionsUsed"] = json::array({mesh.extension});
    doc["extensionsRequired"] = json::array({mesh.extension});
    json ext = {{"bufferView", 0}};
    json primitive = {{"mode", 4}}; // triangles
    if (mesh.extension == pack::kCodecPrismExtension) {
        // Rings and heights, not triangles: no accessors (loamap-inspect --extract writes the
        // extruded triangles as plain glTF). An empty attribute map is written as null.
        primitive["attributes"] = nullptr;
    } else {
        // The data lives in the compressed stream: the accessors have no buffer view.
        const auto accessor = [](std::size_t count, const char *type) {
            return json{{"componentType", 5126}, {"count", count}, {"type", type}};
        };
        json position = accessor(mesh.points, "VEC3");
        position["min"] = std::vector<double>(mesh.minM.begin(), mesh.minM.end());
        position["max"] = std::vector<double>(mesh.maxM.begin(), mesh.maxM.end());
        json indices = accessor(std::size_t(mesh.triangles) * 3, "SCALAR");
        indices["componentType"] = 5125; // unsigned int
        doc["accessors"] = json::array(
            {position, accessor(mesh.points, "VEC3"), accessor(mesh.points, "SCALAR"), indices});
        primitive["attributes"] = {{pack::kAttrPositionName, 0},
                                   {pack::kAttrNormalName, 1},
                                   {pack::kAttrFeatureIdName, 2}};
        primitive["indices"] = 3;
        json ids = json::object();
        for (const auto &[name, id] : mesh.attributeIds)
            ids[name] = id;
        ext["attributes"] = ids;
        // ENU is z-up; glTF is y-up: (x, y, z) -> (x, z, -y), column-major (as doubles: "1.0").
        const std::vector<double> matrix = {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1};
        doc["nodes"] = json::array({json{{"matrix", matrix}, {"mesh", 0}}});
        doc["scene"] = 0;
        doc["scenes"] = json::array({json{{"nodes", {0}}}});
    }
    primitive["extensions"] = {{mesh.extension, ext}};
    doc["meshes"] = json::array({json{{"primitives", json::array({primitive})}}});
    return pack::writeGlb(doc.dump(), bin);
}

} // namespace loamap::prep
