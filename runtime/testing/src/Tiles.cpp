// SPDX-License-Identifier: MIT
#include "codec/GlbContainer.h"
#include "codec/TileCodec.h"

#include <loamap/pack/Format.h>
#include <loamap/testing/Tiles.h>

namespace loamap::testing {

Result<TileMesh> decodeTile(std::span<const std::uint8_t> glb) { return loamap::decodeTile(glb); }

bool isPrismTile(std::span<const std::uint8_t> blob) {
    auto glb = parseGlb(blob);
    if (!glb) return false;
    const auto exts = glb->primitive->find("extensions");
    return exts != glb->primitive->end() && exts->is_object() &&
           exts->contains(pack::kCodecPrismExtension);
}

} // namespace loamap::testing
