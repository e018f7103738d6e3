// SPDX-License-Identifier: MIT
#pragma once

#include "scene.h"

#include <loamap/pack/Manifest.h>

#include <string_view>

namespace loamap::prep {

/** Encodes triangles as a glTF 2.0 binary compressed by the mesh codec `codec`
 *  (codec/MeshEncoders.h; "draco": KHR_draco_mesh_compression). */
Result<std::vector<std::uint8_t>> encodeGlb(const std::vector<const ItemMesh *> &items,
                                            int quantizationBits, std::uint32_t &triangleCount,
                                            std::string_view codec = "draco");

struct TileSet {
    std::vector<pack::TileEntry> entries; ///< offsets and checksums are filled by the writer
    std::vector<std::vector<std::uint8_t>> blobs;
};

/** Quadtree tiling of one LOA's items (split until a tile holds <= maxTriangles). */
Result<void> tileLoa(const std::vector<ItemMesh> &items, std::uint32_t loa,
                     const std::array<double, 4> &boundsM, const Settings &settings, TileSet &out);

} // namespace loamap::prep
