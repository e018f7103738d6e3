// SPDX-License-Identifier: MIT
// The tile codec seam: a tile blob = a glTF container around one compressed mesh.
#pragma once

#include <loamap/Result.h>
#include <loamap/TileMesh.h>

#include <cstdint>
#include <span>

namespace loamap {

/**
 * Decodes a tile blob: a glTF 2.0 binary (codec/GlbContainer) whose single primitive is
 * compressed by one of the registered mesh codecs (codec/MeshCodecs.cpp: today
 * KHR_draco_mesh_compression), chosen from the primitive's extension, with POSITION, NORMAL
 * and _FEATURE_ID_0. Every offset, count and index is checked; malformed bytes give a
 * BadFormat error, never a crash.
 * Thread rules: safe to call concurrently (no GL).
 */
struct TileDecode {
    /** Also the coarser versions far views draw (TileMesh::versions): LOAMAP_prisms tiles only,
     *  at 2, 4, 8 and 16 times the tile's plan quantum (its finest detail), each kept where it has
     *  at most 80 % of the triangles of the version before. */
    bool farVersions = false;
};
Result<TileMesh> decodeTile(std::span<const std::uint8_t> glb, const TileDecode &how = {});

/** The decompressed LOAMAP_prisms stream alone (Format.h), for tests and the fuzz target. */
Result<TileMesh> decodePrismStream(std::span<const std::uint8_t> plain, const TileDecode &how = {});

} // namespace loamap
