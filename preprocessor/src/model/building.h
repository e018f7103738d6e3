// SPDX-License-Identifier: MIT
// A building as the readers make it and the stages read it (model/model.h): its record, and the
// detail (footprint, model mesh, name) a rank of a split may not hold.
#pragma once

#include "geom/polygon.h"

#include <loamap/pack/Manifest.h>

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace loamap::prep {

/** The surfaces of a building from a 3D city model (CityJSON LoD2 roofs and parts),
 *  triangulated: local ENU metres, z above the building's ground, flat normals per surface,
 *  counter-clockwise seen from outside. Shared: copies of a Building share one mesh. */
struct ModelMesh {
    std::vector<glm::vec3> positions, normals;
    std::vector<std::uint32_t> indices;
};

/** A value on the heap, or none, that copies with its owner (a Building's detail, an item's
 *  geometry). */
template <class T> class HeapValue {
  public:
    HeapValue() = default;
    HeapValue(const HeapValue &o) : mValue(o.mValue ? std::make_unique<T>(*o.mValue) : nullptr) {}
    HeapValue(HeapValue &&) noexcept = default;
    HeapValue &operator=(const HeapValue &o) {
        if (this != &o) mValue = o.mValue ? std::make_unique<T>(*o.mValue) : nullptr;
        return *this;
    }
    HeapValue &operator=(HeapValue &&) noexcept = default;
    ~HeapValue() = default;
    const T *get() const { return mValue.get(); }
    T &make() {
        if (!mValue) mValue = std::make_unique<T>();
        return *mValue;
    }
    void reset() { mValue.reset(); }

  private:
    std::unique_ptr<T> mValue;
};

/** A building. Its record (heights, area, centroid, tags, the footprint's box and vertex
 *  count) is on every rank of a split; its footprint, model mesh and name are its detail,
 *  which only the rank that owns its shard keeps (keepOwnShards, split/Split.h; rank 0 also
 *  keeps the names, since it writes every feature). 80 bytes without the detail. */
struct Building {
    std::int64_t osmId = 0; ///< way id, or -relation id
    double heightM = 0.0;   ///< top above ground
    double baseM = 0.0;     ///< bottom above ground (min_height)
    double areaM2 = 0.0;
    glm::dvec2 centroidM{0.0};
    std::uint8_t source = pack::kFeatureSourceOsm; ///< pack::kFeatureSource*
    std::uint8_t lodTenths = 0; ///< the 3D model's LoD x 10 (22: LoD2.2); 0 from OSM
    // Bits, so that the record is 80 bytes, not 88 (every rank holds every building's).
    std::uint8_t tagClass : 2 = 0; ///< 0 none, 1 local tag, 2 city-wide (attraction, wikidata)
    bool heightDefaulted : 1 = false;
    bool taggedLandmark : 1 =
        false; ///< place of worship, tower, castle, historic, attraction, wikidata
    /** Dropped on this rank of a split (keepOwnShards): another rank owns the building's
     *  shard and holds its footprint and mesh. */
    bool away : 1 = false;
    /** Beyond a `--bbox` cut, read for the cells the cut splits (SourceData::cellBoundsM): it
     *  counts in its cell's block and statistics as in the whole input's pack, and is no
     *  feature, item or landmark of this one (the neighbouring box's pack holds it). */
    bool context : 1 = false;

    /** The footprint; empty where away. */
    const Polygon &footprint() const { return mDetail.get() ? mDetail.get()->footprint : kNone; }
    /** Sets the footprint, and with it the box and vertex count every rank keeps. */
    void setFootprint(Polygon footprint);
    /** The box of the footprint (x0, y0, x1, y1) in float, held here or not. Float is within
     *  3 cm of the footprint 1,000 km from the origin, inside the 0.1 m slack of
     *  clip::closingGroups. */
    std::array<float, 4> boxM() const { return mBoxM; }
    /** The vertices of the footprint's outer ring, held here or not. */
    std::uint32_t footprintVertices() const { return mVertices; }
    /** The model's own geometry; null: footprint only, or away. */
    const std::shared_ptr<const ModelMesh> &mesh() const {
        return mDetail.get() ? mDetail.get()->mesh : kNoMesh;
    }
    void setMesh(std::shared_ptr<const ModelMesh> mesh);
    /** Whether the building has a model mesh, held here or not. */
    bool hasModelMesh() const { return mHasMesh; }
    /** The name; empty where not kept. */
    const std::string &name() const { return mDetail.get() ? mDetail.get()->name : kNoName; }
    void setName(std::string name);
    /** Drops the footprint and mesh, and the name unless `keepName` (keepOwnShards). */
    void goAway(bool keepName);
    /** The record of a building held elsewhere, as it travels (wire::write of a Building):
     *  the footprint's box and vertex count, and whether it has a model mesh. */
    /** A copy without the detail (footprint, mesh, name). */
    Building record() const {
        Building r;
        r.osmId = osmId, r.heightM = heightM, r.baseM = baseM, r.areaM2 = areaM2;
        r.centroidM = centroidM, r.source = source, r.lodTenths = lodTenths;
        r.tagClass = tagClass, r.heightDefaulted = heightDefaulted;
        r.taggedLandmark = taggedLandmark, r.away = away, r.context = context;
        r.setHeldElsewhere(mBoxM, mVertices, mHasMesh);
        return r;
    }
    void setHeldElsewhere(std::array<float, 4> boxM, std::uint32_t vertices, bool hasMesh) {
        mBoxM = boxM, mVertices = vertices, mHasMesh = hasMesh;
    }

  private:
    struct Detail {
        Polygon footprint;
        std::shared_ptr<const ModelMesh> mesh;
        std::string name;
    };
    static const Polygon kNone;
    static const std::shared_ptr<const ModelMesh> kNoMesh;
    static const std::string kNoName;
    bool mHasMesh = false;
    std::array<float, 4> mBoxM{};
    std::uint32_t mVertices = 0;
    HeapValue<Detail> mDetail;
};
static_assert(sizeof(void *) != 8 || sizeof(Building) == 80, "a building's record is 80 bytes");

/** The box of a building's footprint (Building::boxM). */
inline std::array<float, 4> footprintBox(const Building &b) { return b.boxM(); }
/** The vertices of the footprint's outer ring, held here or not. */
inline std::size_t footprintVertices(const Building &b) { return b.footprintVertices(); }
/** Whether the building has a model mesh, held here or not. */
inline bool hasModelMesh(const Building &b) { return b.hasModelMesh(); }

} // namespace loamap::prep
