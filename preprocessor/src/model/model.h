// SPDX-License-Identifier: MIT
// The plain data every stage of loamap-pack reads and writes (gltfpack's pattern); the
// stages are declared in their rooms' headers. Math is glm::dvec2 in local ENU metres.
#pragma once

#include "model/building.h"

#include <loamap/Result.h>
#include <loamap/pack/Manifest.h>

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace loamap::prep {

/** Infrastructure weight (thesis Table 3.1); barriers (rail, water, coast) get kMaxWeight. */
inline constexpr int kMaxWeight = 6;

/** What the stages read of a road or area besides its geometry (summaryOf); all a process of a
 *  split knows of one whose geometry it does not hold (split/Holding.h). */
struct LineSummary {
    std::array<double, 4> boxM{};   ///< of its vertices (an area's outer ring), as bounds()
    glm::dvec2 pointM{0.0};         ///< where it is owned: a road's middle, an area's box centre
    std::uint32_t vertices = 0;     ///< a road's; an area's outer ring's
    std::uint32_t holeVertices = 0; ///< an area's holes'
};

struct Road {
    std::int64_t osmId = 0;
    std::vector<glm::dvec2> line;
    int weight = 0;
    std::uint8_t styleClass = 0; ///< 0..5 highway weight, 6 rail, 7 waterway, 8 coastline
    std::string name;
    bool drawn = true;       ///< false: a cell barrier only (a coastline whose sea is drawn)
    std::string ref;         ///< OSM ref (road number)
    std::int8_t oneway = 0;  ///< 1 along the line only, -1 against it, 0 both ways
    bool roundabout = false; ///< part of a roundabout (OSM junction=roundabout)
};

inline constexpr std::uint8_t kCoastlineStyle = 8;

/** Road: a road surface of a 3D city model (CityJSON), drawn flat as a road of
 *  Area::roadStyle on the LOAs whose cells it bounds. */
enum class AreaClass : std::uint8_t { Water = 0, Green = 1, Wood = 2, Road = 3 };

struct Area {
    std::int64_t osmId = 0;
    Polygon polygon;
    AreaClass cls = AreaClass::Green;
    std::string name;
    std::uint8_t source = pack::kFeatureSourceOsm;
    std::uint8_t roadStyle = 1; ///< AreaClass::Road: the road style class (1 minor .. 6 rail)
};

/** A road's or area's summary, made from its geometry. */
LineSummary summaryOf(const Road &road);
LineSummary summaryOf(const Area &area);

/** A named place (OSM node with `place=*` and `name`), for place labels. */
struct Place {
    std::int64_t osmId = 0;
    glm::dvec2 pointM{0.0};
    std::string name;
    std::uint8_t rank =
        0; ///< 5 city, 4 town, 3 suburb/village, 2 quarter, 1 neighbourhood, 0 other
};

/** A named point of interest (OSM node, or a small closed way at its centre). */
struct PoiSource {
    std::int64_t osmId = 0;
    pack::OsmType osmType = pack::OsmType::Node;
    pack::PoiCategory category = pack::PoiCategory::Shop;
    std::uint8_t rank = 0;
    glm::dvec2 pointM{0.0};
    std::string name;
};

struct ReadStats {
    std::uint64_t buildingsRead = 0;
    std::uint64_t buildingsDefaultedHeight = 0;
    std::map<std::string, std::uint64_t> skipped;  ///< reason -> count
    std::map<std::string, std::uint64_t> repaired; ///< tag values replaced -> count (kept features)
    std::uint64_t roads = 0;
    std::uint64_t areas = 0;
};

/** The plan quantum, as a share of the source's positional error (taken as a standard
 *  deviation per axis), that adds 1 % to it: rounding to a grid of step q adds a uniform error
 *  of variance q^2 / 12, and sqrt(1 + q^2 / 12) <= 1.01 holds for q <= 0.49. */
inline constexpr double kQuantumPerAccuracy = 0.49;

/** How far past a `--bbox` cut the flat surfaces reach (areas, the sea, road ribbons):
 *  neighbouring packs' surfaces overlap by twice this, so the background never shows as a
 *  hairline along the cut. Same colours at the same height: the overlap does not show. Blocks
 *  stop at the cut itself: translucent while they fade, an overlap would show as a line. */
inline constexpr double kCutOverlapM = 0.5;

/** What every input reader produces (OSM, CityJSON), in the pack's local frame:
 *  the neutral input of the pipeline. A new format is one reader file plus one row in
 *  io/Readers.cpp. */
struct SourceData {
    double originLatDeg = 0.0;
    double originLonDeg = 0.0;
    std::array<double, 4> boundsM{}; ///< x0, y0, x1, y1
    /** With `--bbox`: the box's corners in the local frame (SW, SE, NE, NW), the box grown by
     *  kCutOverlapM. Flat surfaces are clipped to it, so the edges two
     *  neighbouring packs share are one meridian or parallel (an axis-aligned box in each
     *  pack's frame is not: meridians converge). Empty: the extent is `boundsM`. */
    std::vector<glm::dvec2> cutRingM;
    /** With `--bbox`: where the cells are made, the extent grown by Settings::cutContextM
     *  within the input's extent, so that a cell the cut splits is the whole input's cell, its
     *  block made from its buildings on both sides (Building::context) and then clipped to
     *  the cut. Zero-sized: the cells' extent is `boundsM`. */
    std::array<double, 4> cellBoundsM{};
    /** Bit i: side i of cellBoundsM (x0, y0, x1, y1) is where the reading stopped, inside the
     *  input: a cell reaching it may be larger than this pack sees. */
    std::uint8_t cellBoundsCut = 0;
    /** How many of `buildings` are Building::context (counted before a split drops any). */
    std::uint64_t contextBuildings = 0;
    /** The extent the cells are made over (cellBoundsM where set, else boundsM). */
    const std::array<double, 4> &cellExtentM() const {
        return cellBoundsM[2] > cellBoundsM[0] ? cellBoundsM : boundsM;
    }
    /** Every building; on a process of a split, the part it holds (split/Holding.h). */
    std::vector<Building> buildings;
    std::vector<Road> roads;
    std::vector<Area> areas;
    std::vector<Place> places;
    std::vector<PoiSource> pois; ///< sorted by (type, OSM id)
    /** The sources' notices to show with the map (OSM's licence, the 3D model's, the DEM's). */
    std::vector<std::string> attribution;
    /** Surfaces that bound cells at the finest road weight (1) but are not drawn: the road and
     *  square surfaces of a 3D city model, which has no centrelines (CityJSON). */
    std::vector<Polygon> barriers;
    /** How closely the source places what it maps (m, 0: unknown; OSM, traced from aerial
     *  imagery: 1 m; a surveyed 3D city model: 0.25 m): the finest plan quantum the pack
     *  needs is kQuantumPerAccuracy of it. */
    double positionAccuracyM = 0.0;
    ReadStats stats;
};

struct Settings {
    std::optional<std::array<double, 4>> bboxDeg; ///< lon0, lat0, lon1, lat1
    /** With `--bbox`: how far beyond the box the buildings and roads are read for the cells
     *  the cut splits (SourceData::cellBoundsM). A city's cells, bounded by its roads, are a
     *  few hundred metres across; a cell reaching further beyond the cut is made from what
     *  lies within this. 0: the cut bounds the cells. */
    double cutContextM = 1000.0;
    double defaultHeightM = 9.0;
    /** Heights above this are vandalism or typos (the tallest building on Earth is 828 m): the
     *  tag is ignored and the height defaulted, counted in the report. */
    double maxHeightM = 1000.0;
    double levelHeightM = 3.0;
    /** Buffer half-width per road weight 0..5, then rail, waterway, coastline. */
    std::array<double, 9> halfWidthM{2.0, 4.0, 5.0, 6.0, 8.0, 12.0, 4.0, 5.0, 1.0};
    double areaBufferM = 1.0;         ///< "slightly buffered" non-building areas
    double openingRadiusM = 3.0;      ///< removes slivers thinner than 2r
    bool cellsFromArrangement = true; ///< CGAL Arrangement_2 faces (false: one Clipper pass)
    /** --cell-window-vertices: a threshold whose linework holds more vertices is computed in
     *  windows of about this many (cells/windows.h); 0: always over the whole extent. */
    std::uint32_t cellWindowVertices = 100000;
    double builtUpThreshold = 0.15;
    double closingRadiusM = 8.0;
    double landmarkK = 1.5;
    double landmarkBufferM = 2.0;
    double legiblePx = 48.0; ///< a landmark's d_start: where it would shrink below this
    /** An LOA hands over to the next where its typical element shrinks below this on the
     *  reference view: half a landmark's legible size, since plain buildings and blocks are
     *  not enlarged and stay readable smaller (loaScaleFromData). */
    double loaLegiblePx = 24.0;
    double viewHeightPx = 1080.0;
    double fovYDeg = 45.0;
    std::vector<std::int64_t> extraLandmarkIds; ///< from --landmarks-file
    /** --loa-ranges: the distances (m) at which LOA 1, 2, ... take over; empty: derived from
     *  the data. Increasing; a shorter list goes on by x2.2. */
    std::vector<double> loaEdgesM;
    /** --all-loas: keep the LOAs no camera within kReachExtents sees (generalize/loascale.h). */
    bool allLoas = false;
    std::uint32_t maxTileTriangles = 60000;
    std::string demPath; ///< --dem: terrain from this DEM (empty: none)
    double terrainSpacingM = 30.0;
    int quantizationBits = 14;
    std::string codec = "draco";  ///< mesh codec of terrain (and of city tiles without prisms)
    bool prisms = true;           ///< city tiles as LOAMAP_prisms (false: meshes, --city-geometry)
    double prismQuantumM = 0.05;  ///< LOAMAP_prisms plan quantum, at least
    double prismQuantumZM = 0.01; ///< LOAMAP_prisms height quantum
    int threads = 0;              ///< worker threads (--threads); 0: the hardware's
    /** loamap-pack-mpi: a rank other than 0 keeps its own lines and the cell windows go to the
     *  ranks (keepOwnLinework); false (LOAMAP_SPLIT_LINES=0): every rank keeps every line and
     *  the windows are taken from the node's counter, faster where memory allows. */
    bool splitLines = true;
    bool labels = true;                   ///< label candidates and their glyphs (--labels off)
    std::string labelFont;                ///< --font; empty: DejaVu Sans Bold
    std::string labelFallbackFont;        ///< --fallback-font; empty: GNU FreeSans
    std::string iconFont;                 ///< --icon-font; empty: Font Awesome 4
    std::vector<std::string> attribution; ///< --attribution: notices added to the input's
    std::string crs; ///< --crs EPSG:<code>: the CRS of a CityJSON file without (or over) its own
    std::string lod; ///< --lod: the CityJSON LoD to read ("1", "2", "2.2"); empty: the highest
    std::string osmLinework; ///< --osm FILE: roads and areas for a 3D model without them
    /** --model-geometry: which buildings of a 3D city model keep their own mesh (the rest are
     *  extruded footprints; blocks stay blocks). */
    enum class ModelGeometry : std::uint8_t {
        None,
        Landmarks,
        All
    } modelGeometry = ModelGeometry::Landmarks;
};

/** A generalized cell: its footprint(s), the buildings it aggregates and their statistics. */
struct Cell {
    std::vector<Polygon> shape; ///< the block geometry (cell, or closing of buildings)
    /** Whether there is a block, and its box (x0, y0, x1, y1): kept when the shape is released
     *  once the block is meshed (releaseBlockShapes). */
    bool block = false;
    std::array<float, 4> blockBoxM{};
    double cellAreaM2 = 0.0;
    double sumHA = 0.0;  ///< N = sum h_i a_i
    double sumA = 0.0;   ///< D = sum a_i
    double sumH2A = 0.0; ///< sum h_i^2 a_i, for the variance
    bool sparse = false; ///< replaced by the closing of its buildings
    /** With `--bbox`: the block is the neighbouring pack's (its centre lies beyond the cut).
     *  This pack keeps its feature, without geometry, so that its buildings and finer blocks
     *  still generalize to it (heights and LOAs for their transitions). */
    bool elsewhere = false;
    std::uint32_t parent = 0xFFFFFFFFu; ///< index of the cell it generalizes to (next LOA)
    std::uint32_t featureId = 0;
    double mean() const { return sumA > 0 ? sumHA / sumA : 0.0; }
    double sigma() const;
};

struct LoaLevel {
    int minWeight = 0; ///< roads of at least this weight bound the cells
    std::vector<Cell> cells;
    double volumeErrorBefore = 0.0; ///< |V_block - V_buildings| / V_buildings, whole-cell blocks
    double volumeErrorAfter = 0.0;  ///< ... with the sparse-cell rule
    std::uint32_t cellWindows = 0;  ///< windows its cells were computed in (0: the extent)
};

struct LandmarkInfo {
    std::size_t building = 0; ///< the building's index (SourceData::building)
    /** Its record, without the footprint, mesh and name: every rank holds each landmark's,
     *  whether or not it holds the building. */
    Building record;
    std::uint32_t level = 0;
    double weight = 0.0;
    int weightClass = 0;
    double radiusM = 0.0;
    double dStartM = 0.0;
    double dEndM = 0.0;
    std::string name; ///< the building's (from the rank that holds it: Building::name)
    /** The last LOA whose tiles hold it: at least level + 1, and far enough that the landmark
     *  is drawn over its whole [d_start, d_end] and end blend (landmarkLastLoa()). */
    std::uint32_t lastLoa = 0;
};

/** Where each LOA starts: edgesM[k] is the camera distance at which LOA k takes over (0 for
 *  LOA0). Derived from the data (loaScaleFromData) unless --loa-ranges sets it. */
struct LoaScale {
    std::vector<double> edgesM;
    /** The typical size (m) each LOA's ranges came from: median building, then per cell LOA
     *  the building-area-weighted median cell (0 for the fixed table). */
    std::vector<double> typicalSizeM;
    std::size_t count() const { return edgesM.size(); }
};

/** The result of cell-based generalization over all LOAs. */
struct Generalization {
    LoaScale scale;
    /** cellLoas[k] is LOA k+1 (LOA0 is the buildings themselves). The last is the whole area. */
    std::vector<LoaLevel> cellLoas;
    /** The LOA1 cell of each building this rank holds, in the order of SourceData::buildings
     *  (rank 0 and one process: every building's). */
    std::vector<std::optional<std::uint32_t>> buildingCell;
    std::vector<LandmarkInfo> landmarks; ///< in building order
    /** The landmark that building `index` is, or -1. */
    std::int32_t landmarkOf(std::size_t index) const;
    std::vector<std::string> warnings; ///< what was worked around (CGAL failures), for the report
};

} // namespace loamap::prep
