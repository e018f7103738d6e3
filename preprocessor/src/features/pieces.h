// SPDX-License-Identifier: MIT
// The geometry of one feature before it has an id (features/scene.cpp), the versions of roads and
// areas per LOA that make it (features/linework.cpp), and the buildings' (features/buildings.cpp).
#pragma once

#include "features/scene.h"
#include "split/Wire.h"

#include <array>
#include <memory>
#include <utility>
#include <vector>

namespace loamap::prep {

// The geometry of one feature, before it has an id. Other ranks receive its summary only.
struct Piece {
    std::array<float, 4> boundsM{};
    std::uint8_t first = 0, last = 0, flags = 0;
    bool fuzzy = false;
    ItemMesh mesh;
    /** Roads: the outline ribbon, made on first use. The others have none: an empty one on
     *  every building's piece, on every rank, was 64 bytes each (and its summary on the wire). */
    ItemMesh &casing() {
        if (!mCasing) mCasing = std::make_unique<ItemMesh>();
        return *mCasing;
    }
    /** The casing; null where there is none. */
    const ItemMesh *casingIfAny() const { return mCasing.get(); }

  private:
    std::unique_ptr<ItemMesh> mCasing;
};
static_assert(sizeof(void *) != 8 || sizeof(Piece) == 88, "a travelling piece is 88 bytes");

void write(wire::Writer &w, const std::vector<Piece> &pieces);
bool read(wire::Reader &r, std::vector<Piece> &pieces);

/** Roads: ribbons slightly above the ground, on the LOAs whose cells they bound; centre line
 *  simplified and joins rounded to each LOA's tolerance, a new version only where that saves
 *  vertices. */
std::vector<Piece> roadPieces(const Road &r, const Generalization &g, const SourceData &data,
                              const Settings &s, std::size_t loaCount);

/** Open areas: flat water and green, woods as fuzzy volumes while they read as such, road
 *  surfaces of 3D models on the LOAs whose cells they bound; clipped to the extent, simplified
 *  per LOA, small ones leave the coarser LOAs. Water (`waters`: lakes, rivers, the sea, with
 *  their boxes) is cut out of woods (thesis 3.8.2): no tree stands in it. */
std::vector<Piece>
areaPieces(const Area &a, const Generalization &g, const SourceData &data, const Settings &s,
           std::size_t loaCount,
           const std::vector<std::pair<std::array<double, 4>, const Polygon *>> &waters);

/** Whether a building from a 3D city model is drawn as its own mesh (--model-geometry)
 *  instead of its extruded footprint. */
bool keepsModelMesh(const Building &b, bool landmark, const Settings &s);
/** Where a building's feature comes from (the FSRC section). */
void setSource(pack::Feature &f, const Building &b, bool landmark, const Settings &s);
/** A building's (or landmark's) mesh: its model's surfaces, or its extruded footprint. */
ItemMesh buildingMesh(const Building &b, bool landmark, const Settings &s);
/** The feature id of each building this rank holds (by slot; 0 for a landmark's, drawn as
 *  the landmark): from `first` on in spatial order, which reads every building's centroid, so
 *  rank 0 numbers them and sends each other rank its own buildings' ids. Collective. */
std::vector<std::uint32_t> buildingIds(const SourceData &data, const Generalization &g,
                                       std::uint32_t first, const Split &split);

} // namespace loamap::prep
