// SPDX-License-Identifier: MIT
// The meshes of the features: an item per feature and LOA span, its triangles and prisms,
// and the primitives that make them (extruded prisms, flat polygons, fuzzy woods).
#pragma once

#include "model/model.h"

#include <loamap/pack/Manifest.h>

#include <memory>
#include <string>
#include <vector>

namespace loamap::prep {

/** One 2.5D part of an item: a polygon between two heights, and its cap triangulation (the
 *  LOAMAP_prisms codec stores this instead of triangles; pack::kPrism* flags). */
struct PrismPart {
    Polygon polygon;
    float baseM = 0.0f, topM = 0.0f;
    std::uint8_t flags = 0;
    std::vector<std::array<glm::dvec2, 3>> cap; ///< CGAL's triangles of the polygon
    bool outlined = false; ///< the decoder derives the casing (feature id + 1) from this part
    /** A road: its centre line instead of a polygon (the surface is pack::roadRibbon of it at
     *  topM), with the ribbon's half width and arc tolerance. */
    CutLine line;
    float halfWidthM = 0.0f, toleranceM = 0.0f;
    bool isLine() const { return !line.points.empty(); }
};

/** An item's geometry (ItemMesh::geo): triangles with positions in local ENU metres (float: a
 *  city is < 50 km), and the same item as prism parts. */
struct ItemGeometry {
    std::vector<PrismPart> prisms; ///< the item as 2.5D parts (cleared when draped)
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<std::uint32_t> indices;
    std::string failure; ///< the first face CGAL rejected (see ItemMesh::failedPolygons)
    /** The triangles are left out (positions, normals and indices empty): the prisms make them
     *  again, exactly (leaveOutTriangles), where a codec needs them (withTriangles). */
    bool trianglesLeftOut = false;
    std::uint32_t leftOutTriangles = 0; ///< how many they are
};

/** Leaves out the triangles of `geo` when its prisms make them again exactly: the same
 *  positions, normals and indices, in order, as extrude, flat and fuzzyWood made them (checked
 *  by making them). The prism codec stores the prisms, so an item's triangles, about 40 % of a
 *  pack's peak heap, are then made only for the few parts that do not quantize, and for the
 *  mesh codecs one tile at a time. */
void leaveOutTriangles(ItemGeometry &geo);
/** Puts back the triangles left out (nothing to do otherwise). */
void putBackTriangles(ItemGeometry &geo);

/** One feature's item: ids, LOA span and bounds, and the geometry, which only its maker holds:
 *  behind a pointer, so the copies rank 0 of a split holds of the other ranks' items are 56
 *  bytes instead of 192 (it holds every item of the city: it plans the tiles). */
struct ItemMesh {
    std::uint32_t featureId = 0;
    std::uint8_t firstLoa = 0, lastLoa = 0; ///< the LOAs whose views draw this item
    /** A road casing: the fill's feature id. The prism codec derives it from the fill and
     *  skips this item (the mesh codecs and draped roads store it). */
    std::uint32_t casingOf = 0;
    std::array<float, 6> boundsM{};   ///< min xyz, max xyz
    std::uint32_t failedPolygons = 0; ///< faces whose triangulation CGAL rejected (walls kept)
    /** Made on another rank of the split (split/Split.h): this copy holds no geometry, only
     *  the ids, boundsM, the failure counts and these summaries of the maker's copy. */
    struct Remote {
        std::uint32_t triangles = 0; ///< and so whether it has indices
        std::int16_t rank = -1;      ///< the maker; -1: the geometry is here (kMaxRanks)
        bool hasPrisms = false;
    } remote;
    /** The most ranks a split may have: Remote::rank is 16 bits, which keeps a remote copy at
     *  56 bytes (64 with an int). Every rank reads the whole input, so far fewer make sense. */
    static constexpr int kMaxRanks = 32767;

    /** The geometry, made empty on first use. */
    ItemGeometry &geo() { return mGeo.make(); }
    /** The geometry; an empty one where there is none (a remote copy, a released item). */
    const ItemGeometry &geo() const { return mGeo.get() ? *mGeo.get() : kNoGeometry; }
    /** Frees the geometry (once encoded in its tile, or sent). */
    void release() { mGeo.reset(); }

    bool isRemote() const { return remote.rank >= 0; }
    std::size_t triangleCount() const {
        return isRemote()               ? remote.triangles
               : geo().trianglesLeftOut ? geo().leftOutTriangles
                                        : geo().indices.size() / 3;
    }
    bool hasIndices() const { return triangleCount() > 0; }
    bool hasPrisms() const { return isRemote() ? remote.hasPrisms : !geo().prisms.empty(); }

  private:
    static const ItemGeometry kNoGeometry;
    HeapValue<ItemGeometry> mGeo; ///< copies with the item
};
static_assert(sizeof(void *) != 8 || sizeof(ItemMesh) == 56, "a remote copy is 56 bytes");

struct Scene {
    /** Sorted by id. All of them on rank 0 of a split (it writes the pack), and on another rank
     *  those of the jobs it made (buildScene). */
    std::vector<pack::Feature> features;
    std::uint32_t nextFeatureId = 1; ///< one past the last feature's id, on every rank
    std::vector<pack::Landmark> landmarks;
    /** Every item once, with the LOA span that draws it (LOA0 = buildings), in feature id
     *  order (each item has a feature of its own). All of them on rank 0 of a split, the other
     *  ranks' as summaries (it plans the tiles); on another rank those it made (buildScene). */
    std::vector<ItemMesh> items;
    std::size_t loaCount = 0;
    LoaScale scale;                           ///< where each LOA starts (from Generalization)
    std::vector<std::uint32_t> loaItemCounts; ///< blocks or buildings per LOA (not roads/areas)
    std::uint32_t failedPolygons = 0;         ///< summed over the items (see ItemMesh)
    std::vector<std::string> warnings;        ///< the first few failure messages
};

/** `m` itself, or where its triangles are left out, a copy in `scratch` of its ids, bounds and
 *  triangles (not its prisms: what the mesh codecs and the bounds read). */
const ItemMesh &withTriangles(const ItemMesh &m, ItemMesh &scratch);

/** The triangles of one prism part of `m`, as withTriangles makes them, with `m`'s ids and
 *  bounds: for a codec that stores the other parts as prisms. */
ItemMesh partTriangles(const ItemMesh &m, const PrismPart &part);

/** Extrudes `polygon` between `baseM` and `topM`: walls facing out and a flat roof. */
void extrude(ItemMesh &mesh, const Polygon &polygon, float baseM, float topM,
             bool withBottom = false);
/** A flat polygon at height `z`, facing up. */
void flat(ItemMesh &mesh, const Polygon &polygon, float z);
/** A road's surface at height `z`: `line` widened by `halfWidthM` (pack::roadRibbon, round
 *  joins within `toleranceM`, round caps at the line's own ends), facing up; `outlined`: the
 *  prism decoder adds the casing. */
void ribbon(ItemMesh &mesh, const CutLine &line, float halfWidthM, float toleranceM, float z,
            bool outlined);
/** A wood as a fuzzy volume: extruded to 10 m, roof vertices raised to 8..12 m by
 *  pack::prismNoise of their position (what the runtime's decoder does too). */
void fuzzyWood(ItemMesh &mesh, const Polygon &polygon);
/** Sets mesh.boundsM from its positions. */
void finishBounds(ItemMesh &mesh);

class Split;
/** After the makers changed their items (draping): rank 0's remote copies take the makers'
 *  new summaries (triangles, bounds). Collective; nothing to do in one process. Throws
 *  std::runtime_error on rank 0 when a summary does not decode or names an item of another
 *  maker. */
void shareItemSummaries(Scene &scene, const Split &split);

} // namespace loamap::prep
