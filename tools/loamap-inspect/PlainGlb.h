// SPDX-License-Identifier: MIT
// A decoded tile as a plain glTF 2.0 binary (no compression extension): what
// `loamap-inspect --extract` writes for LOAMAP_prisms tiles, so any glTF tool reads them.
#pragma once

#include <loamap/TileMesh.h>

#include <cstdint>
#include <vector>

namespace loamap::tools {

/** POSITION, NORMAL, _FEATURE_ID_0 (float) and 32-bit indices; ENU z-up turned to glTF y-up
 *  by the node matrix, as the packed tiles do. */
std::vector<std::uint8_t> plainGlb(const TileMesh &mesh);

} // namespace loamap::tools
