// SPDX-License-Identifier: MIT
#include "codec/GlbContainer.h"
#include "codec/TileCodec.h"

#include <loamap/pack/Format.h>
#include <loamap/testing/Tiles.h>

namespace loamap::testing {

Result<DecodedTile> decodeTile(std::span<const std::uint8_t> glb) {
    auto mesh = loamap::decodeTile(glb);
    if (!mesh) return tl::unexpected(mesh.error());
    return DecodedTile{std::move(mesh->positions), std::move(mesh->normals),
                       std::move(mesh->featureIds), std::move(mesh->indices)};
}

bool isPrismTile(std::span<const std::uint8_t> blob) {
    auto glb = parseGlb(blob);
    if (!glb) return false;
    const auto exts = glb->primitive->find("extensions");
    return exts != glb->primitive->end() && exts->is_object() &&
           exts->contains(pack::kCodecPrismExtension);
}

} // namespace loamap::testing
