// SPDX-License-Identifier: MIT
// The preprocessor's side of the tile-codec seam: a mesh encoder compresses a tile's merged
// triangles; the glTF container (GlbWriter.cpp) wraps whatever it returns. A new codec is one
// encoder file plus one row in MeshEncoders.cpp; the runtime's twin is runtime/src/codec/.
#pragma once

#include "features/scene.h"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace loamap::prep {

/** The merged triangles of one tile. */
struct TileGeometry {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<float> featureIds; ///< one per vertex (exact: ids are < 2^24)
    std::vector<std::uint32_t> indices;
};
TileGeometry mergeItems(const std::vector<const ItemMesh *> &items);

/** What an encoder hands the container: the compressed bytes and what the glTF must state
 *  about the decoded mesh (counts and bounds after the codec's own quantization). */
struct EncodedMesh {
    std::vector<std::uint8_t> bytes;
    std::string extension;                                 ///< glTF extension on the primitive
    std::vector<std::pair<std::string, int>> attributeIds; ///< glTF name -> codec attribute id
    std::uint32_t points = 0, triangles = 0;
    std::array<double, 3> minM{}, maxM{};
    bool completeGlb = false; ///< `bytes` is already the whole glTF binary (meshopt)
};

struct MeshEncoder {
    std::string_view name; ///< --codec value
    Result<EncodedMesh> (*encode)(const TileGeometry &geometry, int quantizationBits);
};

/** The encoder named `name`; an InvalidArgument error listing the names otherwise. */
Result<const MeshEncoder *> meshEncoder(std::string_view name);

/** EXT_meshopt_compression + KHR_mesh_quantization (MeshoptEncoder.cpp). */
Result<EncodedMesh> encodeMeshopt(const TileGeometry &geometry, int quantizationBits);

/** KHR_draco_mesh_compression (DracoEncoder.cpp). */
Result<EncodedMesh> encodeDraco(const TileGeometry &geometry, int quantizationBits);

/** LOAMAP_prisms (PrismEncoder.cpp): the items as 2.5D parts, quantized to the given steps;
 *  items without prism parts go as meshes. */
Result<EncodedMesh> encodePrisms(const std::vector<const ItemMesh *> &items, double quantumXyM,
                                 double quantumZM);

/** The glTF 2.0 binary around one encoded mesh (GlbWriter.cpp). */
Result<std::vector<std::uint8_t>> writeTileGlb(const EncodedMesh &mesh);

} // namespace loamap::prep
