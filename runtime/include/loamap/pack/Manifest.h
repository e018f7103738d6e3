// SPDX-License-Identifier: MIT
// In-memory form of a pack's manifest (what Format.h lays out in bytes).
#pragma once

#include <loamap/pack/Format.h>
#include <loamap/pack/Pois.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace loamap::pack {

struct Origin {
    double latDeg = 0.0;
    double lonDeg = 0.0;
    double heightM = 0.0;
    std::array<double, 4> boundsM{}; ///< x0, y0, x1, y1 in local metres
};

struct LoaInfo {
    std::uint32_t index = 0;
    std::uint32_t itemCount = 0;
    /** d_start, d_fullStart, d_fullEnd, d_end in metres (camera to object). */
    std::array<float, 4> rangeM{};
    std::uint32_t firstTile = 0;
    std::uint32_t tileCount = 0;
};

struct TileEntry {
    std::uint32_t loa = 0; ///< kTerrainLoa for terrain
    std::uint32_t level = 0;
    std::uint32_t x = 0;
    std::uint32_t y = 0;
    std::array<float, 6> boundsM{}; ///< min x,y,z, max x,y,z
    std::uint64_t offset = 0;       ///< relative to the blob area
    std::uint64_t size = 0;
    std::uint32_t crc32 = 0;
    std::uint32_t triangleCount = 0;
    std::uint32_t lastLoa = 0; ///< last LOA drawing the tile (== loa unless shared)
};

struct Feature {
    std::uint32_t id = 0;
    FeatureKind kind = FeatureKind::Block;
    std::uint8_t loa = 0;
    std::uint8_t flags = 0;
    std::uint8_t styleClass = 0;
    std::uint32_t generalizesTo = 0;
    std::uint32_t landmarkIndex = kNoLandmark;
    std::array<float, 4> boundsM{}; ///< footprint x0, y0, x1, y1
    float baseM = 0.0f;
    float heightM = 0.0f;
    float sigmaM = 0.0f;
    std::uint8_t lastLoa = 0; ///< last LOA whose tiles hold this feature
    std::int64_t osmId = 0;   ///< source object (ways positive, relations negative; 0: none)
    std::string name;         ///< OSM name, UTF-8 (may be empty)
    std::uint8_t source = kFeatureSourceOsm; ///< where it comes from (FSRC section)
    std::uint8_t lodTenths = 0; ///< a 3D model's LoD x 10 (22: LoD2.2); 0: none (OSM, blocks)
    bool modelMesh = false;     ///< stored as the 3D model's own mesh, not extruded
};

struct Landmark {
    std::uint32_t featureId = 0;
    std::uint32_t level = 0;
    std::int64_t osmId = 0; ///< ways positive, relations negative
    std::string name;
    std::array<float, 2> centroidM{};
    float radiusM = 0.0f;
    float heightM = 0.0f;
    float weight = 0.0f;
    float dStartM = 0.0f;
    float dEndM = 0.0f;
};

/** One road of the network: an OSM highway's centreline through the network's nodes. */
struct NetworkRoad {
    std::int64_t osmId = 0;
    std::uint8_t roadClass = 0; ///< highway weight 0 (paths, service) .. 5 (motorway)
    std::uint8_t flags = 0;     ///< kRoadFlagOneway*, kRoadFlagRoundabout
    std::uint8_t firstLoa = kRoadNotDrawn, lastLoa = 0; ///< the LOAs that draw it
    std::string name, ref;
    std::vector<std::uint32_t> nodes; ///< indices into RoadNetwork::nodesM, along the way
};

/** The road network (ROAD section): nodes several roads share are their junctions. */
struct RoadNetwork {
    std::vector<std::array<float, 2>> nodesM; ///< local metres (kRoadQuantumM grid)
    /** Ground height under each node (m), one per node; empty: no terrain (ground at 0). */
    std::vector<float> nodeHeightsM;
    std::vector<NetworkRoad> roads;
    bool empty() const noexcept { return roads.empty(); }
};

/** Counts for reports: roads, those with a name, junctions (nodes on two or more roads) and
 *  the total centreline length. */
struct RoadSummary {
    std::size_t roads = 0, named = 0, junctions = 0;
    double lengthM = 0.0;
};
RoadSummary summarizeRoads(const RoadNetwork &network);

/** Label kinds. */
enum class LabelKind : std::uint8_t {
    Road = 0,
    Landmark = 1,
    Place = 2,
    Water = 3,
    /** In a pack: the template of altitude labels ("-0123456789 m" shaped, one glyph per
     *  character); at run time: an altitude on an index contour. */
    Contour = 4,
    /** A point of interest's name (Manifest::pois says which POI). */
    Poi = 5,
    /** The character set text laid out at run time uses (markers, attribution): each
     *  character shaped alone, one glyph per codepoint of `text`, in order. */
    Charset = 6,
};
inline constexpr std::uint8_t kLabelKindCount = 7;

/** One glyph of a shaped label: its atlas glyph and its pen position (atlas pixels at
 *  GlyphAtlas::emPx, x along the baseline from the label's start, y up). */
struct LabelGlyph {
    std::uint16_t glyph = 0;
    float xPx = 0.0f, yPx = 0.0f;
};

/** A label candidate: text shaped offline, in visual order, and where it goes. */
struct Label {
    LabelKind kind = LabelKind::Road;
    std::uint8_t rank = 0;                     ///< road class, landmark level, place rank
    std::uint32_t featureId = kNoLabelFeature; ///< landmark labels: the landmark's feature
    std::string text;                          ///< UTF-8, as read (cleaned, maybe cut)
    std::vector<LabelGlyph> glyphs;
    float advancePx = 0.0f; ///< the run's length at emPx
    /** Road labels: the centreline (local metres, z the ground); others: one point. */
    std::vector<std::array<float, 3>> pointsM;
    /** A street's centreline as the roads of the network that make it, in order (index into
     *  RoadNetwork::roads, kLabelRoadReversed set where walked against its points); pointsM
     *  is made from them. Empty: pointsM is stored itself. */
    std::vector<std::uint32_t> roadRuns;
};
inline constexpr std::uint32_t kLabelRoadReversed = 1u << 31;

struct GlyphInfo {
    std::uint16_t x = 0, y = 0, width = 0, height = 0; ///< rectangle in the atlas
    std::int16_t left = 0, top = 0; ///< bitmap's top-left from the pen position (y up)
};

/** Signed-distance glyph atlas (R8, row 0 at the top): 128 is the outline, spreadPx the
 *  distance that maps to 0 / 255. */
struct GlyphAtlas {
    std::uint32_t width = 0, height = 0;
    float emPx = 0.0f, spreadPx = 0.0f;
    std::vector<GlyphInfo> glyphs;
    std::vector<std::uint8_t> pixels;
    bool empty() const noexcept { return glyphs.empty(); }
};

struct TerrainInfo {
    bool present = false;
    float minM = 0.0f;
    float maxM = 0.0f;
    std::array<float, 4> boundsM{};
    std::uint32_t tileCount = 0;
};

struct Manifest {
    Origin origin;
    std::vector<LoaInfo> loas;
    std::vector<TileEntry> tiles;
    std::vector<Feature> features; ///< sorted by id
    std::vector<Landmark> landmarks;
    TerrainInfo terrain;
    RoadNetwork roads;                   ///< empty in packs without the ROAD section
    std::vector<Label> labels;           ///< empty in packs without the LABL section
    GlyphAtlas glyphs;                   ///< the glyphs the labels use (GLYP)
    std::vector<Poi> pois;               ///< in label order (POIS)
    std::vector<Notice> attribution;     ///< the sources' notices (ATTR)
    std::vector<std::uint8_t> edgeWater; ///< 1 where water lies at the box's edge (EDGE)
    /** What the pack's bytes are spent on, as read (not written): each section's FourCC and
     *  decompressed payload size, the stored (compressed) manifest and the tile blobs. */
    struct Costs {
        std::vector<std::pair<std::uint32_t, std::uint64_t>> sections;
        std::uint64_t manifestStored = 0, tileBlobs = 0;
    } costs;
};

/** The feature with `id` (features are sorted by id), or null. */
inline const Feature *findFeature(const Manifest &m, std::uint32_t id) {
    const auto it = std::lower_bound(m.features.begin(), m.features.end(), id,
                                     [](const Feature &f, std::uint32_t v) { return f.id < v; });
    return it != m.features.end() && it->id == id ? &*it : nullptr;
}

/** IEEE CRC-32 (zlib's polynomial) of `size` bytes. */
std::uint32_t crc32(const void *data, std::size_t size, std::uint32_t seed = 0) noexcept;

} // namespace loamap::pack
