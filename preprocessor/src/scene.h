// SPDX-License-Identifier: MIT
// Geometry of every LOA: extruded buildings, blocks and landmarks, road ribbons, flat water
// and green, fuzzy woods; plus the feature table.
#pragma once

#include "model.h"

#include <loamap/pack/Manifest.h>

namespace loamap::prep {

/** One 2.5D part of an item: a polygon between two heights, and its cap triangulation (the
 *  LOAMAP_prisms codec stores this instead of triangles; pack::kPrism* flags). */
struct PrismPart {
    Polygon polygon;
    float baseM = 0.0f, topM = 0.0f;
    std::uint8_t flags = 0;
    std::vector<std::array<glm::dvec2, 3>> cap; ///< CGAL's triangles of the polygon
    bool outlined = false; ///< the decoder derives the casing (feature id + 1) from this part
};

/** Triangles of one feature, positions in local ENU metres (float: a city is < 50 km), and
 *  the same item as prism parts. */
struct ItemMesh {
    std::uint32_t featureId = 0;
    std::uint8_t firstLoa = 0, lastLoa = 0; ///< the LOAs whose views draw this item
    std::vector<PrismPart> prisms;          ///< the item as 2.5D parts (cleared when draped)
    /** A road casing: the fill's feature id. The prism codec derives it from the fill and
     *  skips this item (the mesh codecs and draped roads store it). */
    std::uint32_t casingOf = 0;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<std::uint32_t> indices;
    std::array<float, 6> boundsM{};   ///< min xyz, max xyz
    std::uint32_t failedPolygons = 0; ///< faces whose triangulation CGAL rejected (walls kept)
    std::string failure;              ///< the first such message
    /** Made on another rank of the split (split/Split.h): this copy holds no geometry, only
     *  the ids, boundsM, the failure counts and these summaries of the maker's copy. */
    struct Remote {
        int rank = -1; ///< the maker; -1: the geometry is here
        std::uint32_t triangles = 0;
        bool hasIndices = false, hasPrisms = false;
    } remote;
    bool isRemote() const { return remote.rank >= 0; }
    std::size_t triangleCount() const { return isRemote() ? remote.triangles : indices.size() / 3; }
    bool hasIndices() const { return isRemote() ? remote.hasIndices : !indices.empty(); }
    bool hasPrisms() const { return isRemote() ? remote.hasPrisms : !prisms.empty(); }
};

struct Scene {
    std::vector<pack::Feature> features; ///< sorted by id
    std::vector<pack::Landmark> landmarks;
    /** Every item once, with the LOA span that draws it (LOA0 = buildings). */
    std::vector<ItemMesh> items;
    std::size_t loaCount = 0;
    LoaScale scale;                           ///< where each LOA starts (from Generalization)
    std::vector<std::uint32_t> loaItemCounts; ///< blocks or buildings per LOA (not roads/areas)
    std::uint32_t failedPolygons = 0;         ///< summed over the items (see ItemMesh)
    std::vector<std::string> warnings;        ///< the first few failure messages
};

/** Extrudes `polygon` between `baseM` and `topM`: walls facing out and a flat roof. */
void extrude(ItemMesh &mesh, const Polygon &polygon, float baseM, float topM,
             bool withBottom = false);
/** A flat polygon at height `z`, facing up. */
void flat(ItemMesh &mesh, const Polygon &polygon, float z);
/** A wood as a fuzzy volume: extruded to 10 m, roof vertices raised to 8..12 m by
 *  pack::prismNoise of their position (what the runtime's decoder does too). */
void fuzzyWood(ItemMesh &mesh, const Polygon &polygon);
/** Sets mesh.boundsM from its positions. */
void finishBounds(ItemMesh &mesh);

/** Size of one pixel (m) at distance `d` on the reference view (settings' height, field of
 *  view): the tolerance an LOA's geometry is simplified to. */
double pixelSizeM(double distanceM, const Settings &settings);

class Split;
/** After the makers changed their items (draping): every rank's remote copies take the makers'
 *  new summaries (triangles, bounds). Collective; nothing to do in one process. */
void shareItemSummaries(Scene &scene, const Split &split);

/** The feature table and every feature's geometry (features.cpp). */
Scene buildScene(const SourceData &data, const Generalization &g, const Settings &settings);
/** The same, each feature's geometry made on the rank that owns its shard (split/Split.h): the
 *  scene is the one process's on every rank. */
Scene buildScene(const SourceData &data, const Generalization &g, const Settings &settings,
                 const Split &split);

} // namespace loamap::prep
