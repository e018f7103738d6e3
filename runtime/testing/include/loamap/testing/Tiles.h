// SPDX-License-Identifier: MIT
// A pack's tile as the runtime's tile codecs (runtime/src/codec/) decode it, for the tools that
// check and convert a pack's tiles (loamap-inspect --verify, --extract). Part of loamap_testing.
#pragma once

#include <loamap/Result.h>
#include <loamap/TileMesh.h>

#include <cstdint>
#include <span>

namespace loamap::testing {

/** Decodes a tile blob (a glTF 2.0 binary around one compressed mesh) as the runtime does;
 *  BadFormat for malformed bytes. */
Result<TileMesh> decodeTile(std::span<const std::uint8_t> glb);

/** True for a tile in loamap's own LOAMAP_prisms codec (its primitive names the extension). */
bool isPrismTile(std::span<const std::uint8_t> glb);

} // namespace loamap::testing
