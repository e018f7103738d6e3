// SPDX-License-Identifier: MIT
#include "tiles/codec/MeshEncoders.h"

#include <array>

namespace loamap::prep {

namespace {

constexpr std::array<MeshEncoder, 2> kEncoders{{
    {"draco", encodeDraco},
    {"meshopt", encodeMeshopt},
}};

} // namespace

TileGeometry mergeItems(const std::vector<const ItemMesh *> &items) {
    TileGeometry g;
    for (const ItemMesh *item : items) {
        ItemMesh scratch;
        const ItemMesh *m = &withTriangles(*item, scratch);
        const auto base = static_cast<std::uint32_t>(g.positions.size());
        g.positions.insert(g.positions.end(), m->geo().positions.begin(), m->geo().positions.end());
        g.normals.insert(g.normals.end(), m->geo().normals.begin(), m->geo().normals.end());
        g.featureIds.insert(g.featureIds.end(), m->geo().positions.size(),
                            static_cast<float>(m->featureId));
        for (std::size_t t = 0; t + 2 < m->geo().indices.size(); t += 3)
            for (int c = 0; c < 3; ++c)
                g.indices.push_back(base + m->geo().indices[t + std::size_t(c)]);
    }
    return g;
}

Result<const MeshEncoder *> meshEncoder(std::string_view name) {
    std::string names;
    for (const MeshEncoder &e : kEncoders) {
        if (e.name == name) return &e;
        names += (names.empty() ? "" : ", ") + std::string(e.name);
    }
    return fail(ErrorCode::InvalidArgument,
                "unknown tile codec '" + std::string(name) + "' (known: " + names + ")");
}

} // namespace loamap::prep
