// SPDX-License-Identifier: MIT
// Geometry of every LOA: extruded buildings, blocks and landmarks, road ribbons, flat water
// and green, fuzzy woods; plus the feature table.
#pragma once

#include "model.h"

#include <loamap/pack/Manifest.h>

namespace loamap::prep {

/** Triangles of one feature, positions in local ENU metres (float: a city is < 50 km). */
struct ItemMesh {
    std::uint32_t featureId = 0;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<std::uint32_t> indices;
    std::array<float, 6> boundsM{};   ///< min xyz, max xyz
    std::uint32_t failedPolygons = 0; ///< faces whose triangulation CGAL rejected (walls kept)
    std::string failure;              ///< the first such message
};

struct Scene {
    std::vector<pack::Feature> features; ///< sorted by id
    std::vector<pack::Landmark> landmarks;
    /** items[loa]: meshes drawn at that LOA (LOA0 = buildings). */
    std::vector<std::vector<ItemMesh>> items;
    std::vector<std::uint32_t> loaItemCounts; ///< blocks or buildings per LOA (not roads/areas)
    std::uint32_t failedPolygons = 0;         ///< summed over the items (see ItemMesh)
    std::vector<std::string> warnings;        ///< the first few failure messages
};

/** Extrudes `polygon` between `baseM` and `topM`: walls facing out and a flat roof. */
void extrude(ItemMesh &mesh, const Polygon &polygon, float baseM, float topM,
             bool withBottom = false);
/** A flat polygon at height `z`, facing up. */
void flat(ItemMesh &mesh, const Polygon &polygon, float z);

Scene buildScene(const SourceData &data, const Generalization &g, const Settings &settings);

} // namespace loamap::prep
