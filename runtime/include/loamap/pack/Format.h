// SPDX-License-Identifier: MIT
// THE loamap pack format (.loapack). Layout only, no logic. docs/pack-format.md is the prose
// twin. PackReader reads and PackWriter writes exactly these definitions.
//
// Bump rule: any change to a byte layout, a section's meaning or a limit that a reader must
// know about increments kFormatVersion, updates docs/pack-format.md and the golden blob in
// tests/unit/PackFormatTest.cpp in the same commit. Readers reject other versions.
#pragma once

#include <cstddef>
#include <cstdint>

namespace loamap::pack {

inline constexpr char kMagic[8] = {'L', 'O', 'A', 'P', 'A', 'C', 'K', '\0'};
/** 2: FEAT.lastLoa; 3: road outline style classes; 4: tiles span LOAs (each thing stored
 *  once), LOAMAP_prisms city tiles, KHR_draco / EXT_meshopt mesh tiles; 5: POI and charset
 *  labels, the POIS and ATTR sections; 6: LZMA2 streams, road centre lines in LOAMAP_prisms, the
 *  EDGE section; 7: road nodes on a half-metre grid, feature bounds on a half-metre grid. */
inline constexpr std::uint32_t kFormatVersion = 7;

/** Builds a little-endian FourCC, e.g. fourcc("LOAS"). */
constexpr std::uint32_t fourcc(const char (&s)[5]) {
    return std::uint32_t(std::uint8_t(s[0])) | std::uint32_t(std::uint8_t(s[1])) << 8 |
           std::uint32_t(std::uint8_t(s[2])) << 16 | std::uint32_t(std::uint8_t(s[3])) << 24;
}

// ---- File header: fixed 64 bytes at offset 0, all little-endian -------------------------
//  0  u8[8]  magic
//  8  u32    format version
// 12  u32    header size (64)
// 16  u64    file size in bytes
// 24  u64    manifest offset
// 32  u64    manifest size
// 40  u32    CRC-32 of the manifest bytes
// 44  u32    flags (kHeaderFlagManifestCompressed)
// 48  u64    blob area offset (tile offsets are relative to it)
// 56  u32    CRC-32 of header bytes 0..55
// 60  u32    decompressed manifest size (with kHeaderFlagManifestCompressed; else 0)
inline constexpr std::size_t kHeaderSize = 64;
inline constexpr std::size_t kHeaderVersionOffset = 8;
inline constexpr std::size_t kHeaderSizeOffset = 12;
inline constexpr std::size_t kHeaderFileSizeOffset = 16;
inline constexpr std::size_t kHeaderManifestOffset = 24;
inline constexpr std::size_t kHeaderManifestSizeOffset = 32;
inline constexpr std::size_t kHeaderManifestCrcOffset = 40;
inline constexpr std::size_t kHeaderFlagsOffset = 44;
inline constexpr std::size_t kHeaderBlobOffset = 48;
inline constexpr std::size_t kHeaderCrcOffset = 56; ///< CRC of bytes [0, kHeaderCrcOffset)
inline constexpr std::size_t kHeaderPlainSizeOffset = 60;
/** The manifest bytes are a raw LZMA2 stream (Compress.h; its CRC is over the stored bytes);
 *  decompressed they are the sections below. */
inline constexpr std::uint32_t kHeaderFlagManifestCompressed = 1;

// ---- Manifest: a sequence of sections ---------------------------------------------------
// Each section: u32 FourCC id, u32 record count, u64 payload byte size, then the payload.
// Records of one section have the fixed size below; readers check size == count * record.
// Unknown section ids are skipped (forward compatible within one version).
inline constexpr std::size_t kSectionHeaderSize = 16;

/** Origin and extent. One record:
 *  0 f64 lat, 8 f64 lon, 16 f64 height (WGS84, degrees / metres: the ENU origin),
 *  24 f64[4] bounds x0, y0, x1, y1 (local metres). */
inline constexpr std::uint32_t kSectionOrigin = fourcc("ORIG");
inline constexpr std::size_t kOriginRecordSize = 56;

/** Levels of abstraction. Per record:
 *  0 u32 index, 4 u32 item count, 8 f32[4] range d_start, d_fullStart, d_fullEnd, d_end (m),
 *  24 u32 first tile index, 28 u32 tile count. */
inline constexpr std::uint32_t kSectionLoas = fourcc("LOAS");
/** The farthest camera a viewer allows over a pack, in its extent's longer sides (loamap-view
 *  zooms out this far): loamap-pack stores only the LOAs that take over before it. */
inline constexpr double kReachExtents = 4.0;
inline constexpr std::size_t kLoaRecordSize = 32;

/** Tile index. Per record:
 *  0 u32 loa (first LOA whose views draw the tile; kTerrainLoa for terrain tiles),
 *  4 u32 quadtree level, 8 u32 x, 12 u32 y,
 *  16 f32[6] bounds min x,y,z max x,y,z (local metres), 40 u64 blob offset, 48 u64 blob size,
 *  56 u32 CRC-32 of the blob, 60 u32 triangle count (after decoding),
 *  64 u32 last LOA whose views draw the tile (>= loa; kTerrainLoa for terrain), 68 u32 0.
 *  A feature that several LOAs show unchanged (a landmark, a major road, a lake) is stored once,
 *  in a tile whose span [loa, last LOA] covers them. Tiles are sorted by (loa, last LOA).
 *  Blobs are glTF 2.0 binaries (.glb), one primitive compressed by one of the codecs below. */
inline constexpr std::uint32_t kSectionTiles = fourcc("TILE");
inline constexpr std::size_t kTileRecordSize = 72;
inline constexpr std::uint32_t kTerrainLoa = 0xFFFFFFFFu;
/** Grid cells per terrain tile side at every LOD (the runtime's pixel-error rule needs it). */
inline constexpr int kTerrainTileCells = 64;

// ---- Tile blobs: glTF 2.0 binary with one mesh primitive -------------------------------
/** Attribute names of a tile primitive (vertex positions in local metres, unit normals, the
 *  feature id as a float per vertex). */
inline constexpr char kAttrPositionName[] = "POSITION";
inline constexpr char kAttrNormalName[] = "NORMAL";
inline constexpr char kAttrFeatureIdName[] = "_FEATURE_ID_0";
/** Mesh codecs a tile may use, by glTF extension name. */
inline constexpr char kCodecDracoExtension[] = "KHR_draco_mesh_compression";
inline constexpr char kCodecMeshoptExtension[] = "EXT_meshopt_compression";
/** 2.5D city geometry, extruded on load (the layout below). */
inline constexpr char kCodecPrismExtension[] = "LOAMAP_prisms";

// ---- LOAMAP_prisms: rings and heights instead of triangles -------------------------------
// The primitive's extension object is {"bufferView": i}; the view holds u32 magic "LPRM",
// u32 decompressed size, then a raw LZMA2 stream (Compress.h). Decompressed, all integers are
// LEB128 varints ("v"; "z": zigzag-signed), coordinates integers in units of the quanta:
//   v quantum xy (micrometres), v quantum z (micrometres), v item count, v byte size of the
//   structure column, v byte size of the x column; then three columns: structure, x deltas,
//   y deltas (every "z dx" below goes to the x column, every "z dy" to the y column, all else
//   to the structure column, in item order). Per item:
//   z feature id delta (from the previous item; the first from 0), u8 item type.
//   Prism (type & 3 == 0, flags in bits 2..6 kPrism*): z base, v top - base,
//     v ring count (first outer, counter-clockwise; then holes, clockwise), per ring v vertex
//     count; vertices as z dx, z dy from the previous vertex (across rings and items, from
//     (0, 0)); unless kPrismFan: v cap triangle count, 3 v indices per triangle into the
//     item's vertices in ring order (none with kPrismEars either: earClipPolygon of the
//     rings, holes bridged, EarClip.h, on the integer coordinates). Decoded: the cap at the top
//     (normal +z), with kPrismBottom the reversed cap at the base (-z), with kPrismWalls a quad per
//     ring edge (outward normal). With kPrismFuzzy and kPrismCap (a wood) instead: the canopy and
//     walls of pack::woodCanopy (WoodCanopy.h) over the rings and that cap, heights base + (top -
//     base) * (0.8 + 0.4 * prismNoise(x, y)); the tile's triangle count includes them.
//   Outlined prism (type & 3 == 2): a prism, then its derived outline (kPrismTypeOutlined).
//   Road line (type & 3 == 3, kPrismTypeRoad; flags kRoadRound*, kRoadOutlined): z height,
//     v half width, v arc tolerance (both in the z quantum), v point count (>= 2), the points
//     as z dx, z dy. Decoded: pack::roadRibbon (RoadRibbon.h) of the line at the height,
//     normal +z; with kRoadOutlined also its casing, the ribbon kPrismOutlineWidthM wider,
//     kPrismOutlineDropM below, feature id + 1.
//   Mesh (type & 3 == 1, draped or otherwise non-prism items): v vertex count, per vertex
//     z dx, z dy, z dz from the previous vertex and i8[3] normal * 127, v triangle count,
//     3 z index deltas (from the previous index) per triangle.
inline constexpr std::uint32_t kPrismMagic = 0x4D52504C; // "LPRM"
inline constexpr std::uint8_t kPrismTypePrism = 0;
inline constexpr std::uint8_t kPrismTypeMesh = 1;
/** A flat prism (a road) whose outline (casing) the decoder derives: the rings offset outward
 *  by kPrismOutlineWidthM (mitred; a turn sharper than ~140° is not mitred), kPrismOutlineDropM
 * below the cap, with the cap's triangulation and feature id + 1. */
inline constexpr std::uint8_t kPrismTypeOutlined = 2;
/** A road's centre line, widened by the decoder (pack::roadRibbon): bits 2..4 below. */
inline constexpr std::uint8_t kPrismTypeRoad = 3;
inline constexpr std::uint8_t kRoadRoundStart = 1u << 2; ///< else cut (at the pack's extent)
inline constexpr std::uint8_t kRoadRoundEnd = 1u << 3;
inline constexpr std::uint8_t kRoadOutlined = 1u << 4; ///< the decoder adds the casing
inline constexpr float kRoadMaxHalfWidthM = 500.0f;
inline constexpr float kPrismOutlineWidthM = 1.0f;
inline constexpr float kPrismOutlineDropM = 0.25f;
inline constexpr std::uint8_t kPrismCap = 1u << 2;
inline constexpr std::uint8_t kPrismBottom = 1u << 3;
inline constexpr std::uint8_t kPrismWalls = 1u << 4;
inline constexpr std::uint8_t kPrismFuzzy = 1u << 5;
inline constexpr std::uint8_t kPrismFan = 1u << 6; ///< cap = fan from vertex 0 (convex ring)
/** Cap = pack::earClipPolygon of the rings (EarClip.h; the writer checked it covers them). */
inline constexpr std::uint8_t kPrismEars = 1u << 7;
inline constexpr std::uint64_t kMaxPrismPlainBytes = 1ull << 28;
inline constexpr std::uint32_t kMaxTileVertices = 1u << 26;

/** What a feature is (styling and picking). */
enum class FeatureKind : std::uint8_t {
    Building = 0, ///< LOA0 building from its own footprint
    Block = 1,    ///< generalized cell block
    Landmark = 2, ///< landmark building (kept on every LOA)
    Road = 3,
    Water = 4,
    Green = 5, ///< grass, park, meadow, cemetery...
    Wood = 6,  ///< forest, wood: fuzzy extruded volume
    Terrain = 7,
    Ground = 8, ///< the whole-area slab of the coarsest LOA
};
inline constexpr std::uint8_t kFeatureKindCount = 9;

/** Feature table (thesis Table 4.2, once per feature instead of per vertex). Record count =
 *  feature count; the payload is columns, each over all features in id order, of LEB128
 *  varints (v; z: zigzag-signed) and bytes (u8):
 *  v id delta (from the previous id; ids start at 1 and ascend; the id in tiles and picking),
 *  u8 kind, u8 loa, u8 last LOA whose tiles hold the feature (== loa for blocks and
 *  buildings; roads, areas and landmarks span several LOAs and are stored once, in a tile of
 *  that span), u8 flags (kFeatureFlag*), u8 style class (road class, area class),
 *  v generalizes-to (0 = none, else zigzag(target - the previous feature's target) + 1, the
 *  first from 0), v landmark index + 1 (0 = none),
 *  footprint bounds on the kFeatureBoundsQuantumM grid: z x0, z y0 (deltas from the previous
 *  feature's), v width, v height; z base height, z height (top above the base plane),
 *  z height spread sigma, all in kFeatureHeightQuantumM; z OSM id delta (ways positive,
 *  relations negative, 0 none); v name length (UTF-8, the names in feature order at the start
 *  of the string section). */
inline constexpr std::uint32_t kSectionFeatures = fourcc("FEAT");
/** Bounds are widened outward to half a metre, half OSM's positional accuracy. */
inline constexpr double kFeatureBoundsQuantumM = 0.5;
inline constexpr double kFeatureHeightQuantumM = 0.01;
inline constexpr std::uint8_t kFeatureFlagLandmark = 1;
/** A finer version of the same source object is stored for the LOAs before `loa`. */
inline constexpr std::uint8_t kFeatureFlagFinerVersion = 2;
/** A coarser version of the same source object is stored for the LOAs after `last LOA`. */
inline constexpr std::uint8_t kFeatureFlagCoarserVersion = 4;
/** Road features with style class kRoadOutlineStyle + c are the outline (casing) of class c. */
inline constexpr std::uint8_t kRoadOutlineStyle = 16;
inline constexpr std::uint32_t kNoLandmark = 0xFFFFFFFFu;

/** Feature sources (optional; added within v4: older readers skip it, and a pack without it
 *  is all OSM). Count = the features not from OSM or not extruded; payload varints per
 *  record, in ascending id order: v id delta (from the previous record's id, the first from
 *  0), u8 source (kFeatureSource*), u8 LoD x 10 of the 3D model (22: LoD2.2; 0 none),
 *  u8 geometry (0 extruded footprint or generalized, 1 the model's own mesh). Written only
 *  when it has records. */
inline constexpr std::uint32_t kSectionFeatureSources = fourcc("FSRC");
inline constexpr std::uint8_t kFeatureSourceOsm = 0;
inline constexpr std::uint8_t kFeatureSourceCityJson = 1;
/** An OSM node (a monument or tower mapped as a point, drawn as a small prism): the FEAT OSM id
 *  is the node's. */
inline constexpr std::uint8_t kFeatureSourceOsmNode = 2;
inline constexpr std::uint8_t kFeatureSourceCount = 3;

/** Landmark table. Per record:
 *  0 u32 feature id, 4 u32 hierarchy level, 8 i64 OSM id (ways positive, relations
 *  negative), 16 u32 name offset, 20 u32 name length (UTF-8 in the string section),
 *  24 f32[2] centroid (local metres), 32 f32 footprint radius (m), 36 f32 height (m),
 *  40 f32 weight, 44 f32 d_start (m), 48 f32 d_end (m, +inf allowed), 52 u32 reserved. */
inline constexpr std::uint32_t kSectionLandmarks = fourcc("LMRK");
inline constexpr std::size_t kLandmarkRecordSize = 56;

/** String bytes (UTF-8, not terminated); record size 1. */
inline constexpr std::uint32_t kSectionStrings = fourcc("STRS");

/** Terrain summary (0 or 1 record): 0 f32 min m, 4 f32 max m, 8 f32[4] bounds x0,y0,x1,y1,
 *  24 u32 tile count, 28 u32 reserved. */
inline constexpr std::uint32_t kSectionTerrain = fourcc("TERR");
inline constexpr std::size_t kTerrainRecordSize = 32;

/** Road network (optional): the centrelines of the OSM highways, with junctions as
 *  shared nodes, numbered in the order the roads first name them. Count = roads; payload
 *  varints (LEB128, z = zigzag): v node count; u8 1 when node heights follow (else 0); then per
 *  road: z OSM way id delta (from the previous road's), u8 class (highway weight 0..5), u8 flags
 *  (kRoadFlagOneway*, kRoadFlagRoundabout), u8 first LOA, u8 last LOA (first 0xFF: not
 *  drawn), v name length + UTF-8 bytes, v ref length + bytes, v point count (>= 2), then per
 *  point v back: 0 for the next new node, followed by z dx, z dy (kRoadQuantumM, from the
 *  previous point, across roads; the first from (0, 0)) and with heights z dz
 *  (kRoadHeightQuantumM; the ground under
 *  it, from the previous new node's; the first from 0); else the node `back` places before the
 *  next new one. Nodes no road names follow the roads, each as a new node. */
inline constexpr std::uint32_t kSectionRoads = fourcc("ROAD");
/** Road nodes lie on a half-metre grid (half OSM's positional accuracy); their heights on
 *  a decimetre grid. */
inline constexpr double kRoadQuantumM = 0.5;
inline constexpr double kRoadHeightQuantumM = 0.1;
inline constexpr std::uint8_t kRoadFlagOnewayForward = 1;  ///< drive along the points only
inline constexpr std::uint8_t kRoadFlagOnewayBackward = 2; ///< drive against them only
inline constexpr std::uint8_t kRoadFlagRoundabout = 4;     ///< part of a roundabout
inline constexpr std::uint8_t kRoadFlagsKnown = 7;         ///< the bits a reader accepts
inline constexpr std::uint8_t kRoadNotDrawn = 0xFF;
inline constexpr std::uint32_t kMaxRoads = 1u << 22;
inline constexpr std::uint32_t kMaxRoadNodes = 1u << 26;
inline constexpr std::uint32_t kMaxRoadText = 1024; ///< bytes of a name or ref

/** Labels (optional): text shaped offline. Count = labels; payload varints: per
 *  label u8 kind (LabelKind), u8 rank, v feature id + 1 (0: none), v text length + UTF-8
 *  (<= kMaxLabelText), v glyph count (<= kMaxLabelGlyphs), per glyph v atlas glyph, z x, z y
 *  (1/16 px at the atlas' emPx, x from the previous glyph's), v advance (1/16 px), v point
 *  count (1..kMaxLabelPoints), points z dx, z dy, z dz (kLabelQuantumM, from the previous
 *  point; the first from 0); or, for a street made of the network's roads (ROAD), v 0, v run
 *  count, per run v (zigzag(road index - the previous run's, the first from 0) << 1 | 1 when
 *  walked against the road's points): the points are the roads' nodes in that order (a node
 *  shared by two runs once), z the node height (0 without). */
inline constexpr std::uint32_t kSectionLabels = fourcc("LABL");
inline constexpr double kLabelQuantumM = 0.1;
/** The glyph atlas the labels use (0 or 1 section, count = glyphs): varints v width,
 *  v height (<= kMaxAtlasSide), v emPx * 16, v spreadPx * 16, per glyph v x, v y, v width,
 *  v height, z left, z top; then width * height bytes, row 0 at the top: each pixel's level
 *  (atlasLevel, 6 bits) minus the level of the pixel to its left (0 at a row's start), mod
 *  kAtlasLevels; the reader's R8 texel is atlasValue(level). */
inline constexpr std::uint32_t kSectionGlyphs = fourcc("GLYP");
inline constexpr std::uint32_t kAtlasLevels = 64;
constexpr std::uint32_t atlasLevel(std::uint8_t px) {
    return (std::uint32_t(px) * (kAtlasLevels - 1) + 127) / 255;
}
constexpr std::uint8_t atlasValue(std::uint32_t level) {
    return std::uint8_t((level * 255 + (kAtlasLevels - 1) / 2) / (kAtlasLevels - 1));
}
inline constexpr std::uint32_t kNoLabelFeature = 0xFFFFFFFFu;
inline constexpr std::uint32_t kMaxLabels = 1u << 20;
inline constexpr std::uint32_t kMaxLabelText = 1024;
inline constexpr std::uint32_t kMaxLabelGlyphs = 256;
inline constexpr std::uint32_t kMaxLabelPoints = 1u << 16;
inline constexpr std::uint32_t kMaxAtlasSide = 4096;
inline constexpr std::uint32_t kMaxAtlasGlyphs = 1u << 16;

/** Points of interest (optional; Pois.h), count = POIs; payload varints per POI, in label
 *  order: v label index delta (from the previous POI's; the first from 0; the label, of kind
 *  Poi, holds the name, point and rank), z OSM id delta (from the previous POI's), u8 OSM type
 *  (0 node, 1 way, 2 relation), u8 category (< kPoiCategoryCount), v icon glyph (atlas). */
inline constexpr std::uint32_t kSectionPois = fourcc("POIS");
inline constexpr std::uint32_t kMaxPois = 1u << 20;
/** Attribution (optional): the sources' notices to show with the map, count = notices;
 *  payload per notice u8 flags (kNoticeOnMap: drawn in the map's corner; else credited only),
 *  v length (1..kMaxAttributionText) + UTF-8 bytes. */
inline constexpr std::uint32_t kSectionAttribution = fourcc("ATTR");
inline constexpr std::uint32_t kMaxAttributionText = 512;
/** What lies at the pack's edge (optional): count = samples (4..kMaxEdgeSamples, a multiple of
 *  4), counter-clockwise around the box from (x0, y0), a quarter of them per side, each at the
 *  middle of its share of the side; a byte each, 1 where water lies at the edge, else 0. The
 *  runtime draws land or water beyond the extent from it. */
inline constexpr std::uint32_t kSectionEdge = fourcc("EDGE");
inline constexpr std::uint32_t kMaxEdgeSamples = 1024;
inline constexpr std::uint32_t kMaxAttributionStrings = 64;
inline constexpr std::uint8_t kNoticeOnMap = 1;

// ---- Limits (a reader rejects anything larger before allocating) ------------------------
inline constexpr std::uint32_t kMaxLoas = 16;
inline constexpr std::uint32_t kMaxTiles = 1u << 20;
inline constexpr std::uint32_t kMaxFeatures = 1u << 24; // ids are 24-bit in the id buffer
inline constexpr std::uint32_t kMaxLandmarkRecords =
    1u << 16; // landmark table rows (not the 64 enhanced at once)
inline constexpr std::uint64_t kMaxManifestBytes = 1ull << 30;

} // namespace loamap::pack
