// SPDX-License-Identifier: MIT
#include "MeshCodecs.h"

#include <loamap/pack/Format.h>

#include <array>

namespace loamap {

namespace {

constexpr std::array<MeshDecoder, 2> kDecoders{{
    {pack::kCodecPrismExtension, decodePrisms},
    {pack::kCodecDracoExtension, decodeDraco},
}};

} // namespace

std::span<const MeshDecoder> meshDecoders() { return kDecoders; }

Result<TileMesh> decodeTile(std::span<const std::uint8_t> bytes, const TileDecode &how) {
    auto glb = parseGlb(bytes);
    if (!glb) return tl::unexpected(glb.error());
    const auto exts = glb->primitive->find("extensions");
    if (exts != glb->primitive->end() && exts->is_object())
        for (const MeshDecoder &d : kDecoders)
            if (auto e = exts->find(d.extension); e != exts->end() && e->is_object())
                return d.decode(*glb, *e, how);
    if (auto used = glb->document.find("extensionsUsed");
        used != glb->document.end() && used->is_array())
        for (const auto &name : *used)
            if (name.is_string() && name.get<std::string>() == pack::kCodecMeshoptExtension)
                return decodeMeshopt(*glb);
    return fail(ErrorCode::BadFormat, "tile primitive uses no known mesh codec (LOAMAP_prisms, "
                                      "KHR_draco_mesh_compression, EXT_meshopt_compression)");
}

} // namespace loamap
