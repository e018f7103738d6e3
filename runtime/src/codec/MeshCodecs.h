// SPDX-License-Identifier: MIT
// Mesh codecs behind the tile-codec seam, chosen by the glTF extension on the primitive. A new
// codec is one decoder file plus one row in MeshCodecs.cpp.
#pragma once

#include "GlbContainer.h"
#include "TileCodec.h"

#include <span>
#include <string_view>

namespace loamap {

struct MeshDecoder {
    std::string_view extension; ///< glTF extension name on the primitive
    /** Decodes the primitive whose extension object is `ext`. */
    Result<TileMesh> (*decode)(const GlbPrimitive &glb, const nlohmann::json &ext,
                               const TileDecode &how);
};

std::span<const MeshDecoder> meshDecoders();

/** LOAMAP_prisms: 2.5D items extruded on load (PrismDecoder.cpp). */
Result<TileMesh> decodePrisms(const GlbPrimitive &glb, const nlohmann::json &ext,
                              const TileDecode &how);

/** EXT_meshopt_compression + KHR_mesh_quantization, as loamap-pack --codec meshopt writes it
 *  (MeshoptDecoder.cpp). The extension sits on buffer views, not on the primitive. */
Result<TileMesh> decodeMeshopt(const GlbPrimitive &glb);

/** KHR_draco_mesh_compression (DracoDecoder.cpp). */
Result<TileMesh> decodeDraco(const GlbPrimitive &glb, const nlohmann::json &ext,
                             const TileDecode &how);

} // namespace loamap
