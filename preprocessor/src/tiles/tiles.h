// SPDX-License-Identifier: MIT
#pragma once

#include "features/scene.h"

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

/** Quadtree tiling of the items that the LOAs firstLoa..lastLoa share (split until a tile
 *  holds <= maxTriangles), city tiles as LOAMAP_prisms on a `planQuantumM` grid unless
 *  settings say meshes. */
Result<void> tileSpan(const std::vector<const ItemMesh *> &items, std::uint32_t firstLoa,
                      std::uint32_t lastLoa, const std::array<double, 4> &boundsM,
                      const Settings &settings, TileSet &out, double planQuantumM = 0.05);
class Split;
/** The same, each tile encoded on the rank that made most of its triangles, the others sending
 *  it their items' geometry (split/Split.h). `out` is the one process's on rank 0, which writes
 *  the pack; the other ranks get the same entries and empty blobs (gatherTilesToWriter). Each
 *  item's geometry is released once it is encoded or sent (its ids, bounds and LOA span stay). */
Result<void> tileSpan(const std::vector<ItemMesh *> &items, std::uint32_t firstLoa,
                      std::uint32_t lastLoa, const std::array<double, 4> &boundsM,
                      const Settings &settings, TileSet &out, double planQuantumM,
                      const Split &split);

} // namespace loamap::prep
