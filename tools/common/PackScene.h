// SPDX-License-Identifier: MIT
// Turns one LOA of a pack into coloured meshes for the foundation renderer (a stop-gap until
// the runtime issue brings the streaming pack renderer).
#pragma once

#include <loamap/Mesh.h>
#include <loamap/pack/PackReader.h>

namespace loamap::tools {

/** Decodes every tile of `loa` into one mesh, coloured by feature kind. Counts bad tiles. */
Result<MeshData> loadPackLoa(const pack::PackReader& reader, std::uint32_t loa, int& badTiles);

} // namespace loamap::tools
