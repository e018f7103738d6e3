// SPDX-License-Identifier: MIT
#include "PackScene.h"

#include <loamap/TileMesh.h>

#include <algorithm>
#include <cstdio>

namespace loamap::tools {

namespace {

glm::u8vec4 colourOf(const pack::Feature* f) {
    using K = pack::FeatureKind;
    if (!f) return {200, 200, 200, 255};
    switch (f->kind) {
    case K::Building: return {226, 214, 196, 255};
    case K::Block: return f->styleClass ? glm::u8vec4(214, 196, 170, 255) : glm::u8vec4(222, 206, 182, 255);
    case K::Landmark: return {196, 84, 64, 255};
    case K::Road: return f->styleClass >= 4 ? glm::u8vec4(250, 200, 90, 255) : glm::u8vec4(252, 252, 248, 255);
    case K::Water: return {140, 185, 225, 255};
    case K::Green: return {176, 214, 150, 255};
    case K::Wood: return {110, 160, 100, 255};
    case K::Terrain: return {200, 190, 160, 255};
    case K::Ground: return {235, 232, 224, 255};
    }
    return {200, 200, 200, 255};
}

} // namespace

Result<MeshData> loadPackLoa(const pack::PackReader& reader, std::uint32_t loa, int& badTiles) {
    const auto& m = reader.manifest();
    if (loa >= m.loas.size())
        return fail(ErrorCode::InvalidArgument, "LOA " + std::to_string(loa) + " does not exist (pack has " +
                                                    std::to_string(m.loas.size()) + ")", reader.path());
    MeshData out;
    const pack::LoaInfo& info = m.loas[loa];
    for (std::uint32_t t = info.firstTile; t < info.firstTile + info.tileCount; ++t) {
        auto blob = reader.tileBlob(t);
        auto tile = blob ? decodeTile(*blob) : Result<TileMesh>(tl::unexpected(blob.error()));
        if (!tile) {
            std::fprintf(stderr, "loamap: skipping tile %u: %s\n", t, tile.error().describe().c_str());
            ++badTiles;
            continue;
        }
        const auto base = static_cast<std::uint32_t>(out.vertices.size());
        for (std::size_t i = 0; i < tile->positions.size(); ++i) {
            const std::uint32_t id = tile->featureIds[i];
            auto it = std::lower_bound(m.features.begin(), m.features.end(), id,
                                       [](const pack::Feature& f, std::uint32_t v) { return f.id < v; });
            const pack::Feature* f = (it != m.features.end() && it->id == id) ? &*it : nullptr;
            out.vertices.push_back({tile->positions[i], tile->normals[i], colourOf(f)});
        }
        for (std::uint32_t i : tile->indices) out.indices.push_back(base + i);
    }
    return out;
}

} // namespace loamap::tools
