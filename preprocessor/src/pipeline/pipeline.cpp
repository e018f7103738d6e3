// SPDX-License-Identifier: MIT
#include "pipeline/pipeline.h"

#include "diag/RssPeaks.h"
#include "features/roadnetwork.h"
#include "features/sea.h"
#include "features/versions.h"
#include "generalize/generalize.h"
#include "generalize/loascale.h"
#include "io/LocalFrame.h"
#include "io/Readers.h"
#include "split/Split.h"
#include "terrain/terrain.h"
#include "text/Icons.h"
#include "text/Labels.h"

#include <loamap/pack/PackWriter.h>

#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace loamap::prep {

namespace {

class Timer {
  public:
    Timer(std::vector<StageTime> &out, const Progress &p, std::string name)
        : mOut(out), mName(std::move(name)) {
        if (p) p(mName, 0.0);
    }
    ~Timer() {
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - mStart).count();
        mOut.push_back({mName, seconds, mPeak.close()});
        peaks::addStage(mName, mOut.back().peakMiB);
    }

  private:
    std::vector<StageTime> &mOut;
    std::string mName;
    peaks::Scope mPeak;
    std::chrono::steady_clock::time_point mStart = std::chrono::steady_clock::now();
};

using Spans = std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<ItemMesh *>>;

// Rank 0 holds every item and so every LOA span; another rank holds its own items only, and
// takes part in the tiling of each span (collective) with those it has, perhaps none.
void spansOfRank0(Spans &spans, const Split &split) {
    if (split.size() <= 1) return;
    wire::Writer w;
    if (split.rank() == 0)
        for (const auto &entry : spans)
            w.pod(entry.first.first), w.pod(entry.first.second);
    const auto all = split.allGather(std::move(w.bytes()));
    wire::Reader rd(all[0]);
    while (rd.ok() && !rd.done()) {
        std::uint32_t first = 0, last = 0;
        if (!rd.pod(first) || !rd.pod(last))
            throw std::runtime_error("rank 0 sent LOA spans that do not decode");
        spans[{first, last}]; // empty where this rank made none of its items
    }
    if (spans.size() * 2 * sizeof(std::uint32_t) != all[0].size())
        throw std::runtime_error("rank " + std::to_string(split.rank()) +
                                 " holds items of a LOA span rank 0 does not");
}

} // namespace

namespace {

// The --bbox box within the input's extent, grown by kCutOverlapM: its corners (SW, SE, NE,
// NW) in the local frame. Where the box reaches beyond the input, the ring's side is the
// extent's (as a pack without a box has it), so the coast's open ends meet it there; the sides
// that cut the input stay on the box's meridian and parallel, shared with the neighbour.
std::vector<glm::dvec2> cutRing(const SourceData &data, const std::array<double, 4> &bb) {
    const LocalFrame frame(data.originLatDeg, data.originLonDeg);
    const auto &b = data.boundsM; // the extent within the box
    glm::dvec2 lo(1e9), hi(-1e9);
    for (const glm::dvec2 c : {glm::dvec2(b[0], b[1]), glm::dvec2(b[2], b[1]),
                               glm::dvec2(b[2], b[3]), glm::dvec2(b[0], b[3])}) {
        const glm::dvec2 g(frame.toGeodetic(glm::dvec3(c, 0.0)));
        lo = glm::min(lo, g), hi = glm::max(hi, g);
    }
    const double dLat = kCutOverlapM / 111132.0,
                 dLon = kCutOverlapM / (111320.0 * std::cos(glm::radians(data.originLatDeg)));
    const double w = std::max(bb[0], lo.x) - dLon, s = std::max(bb[1], lo.y) - dLat,
                 e = std::min(bb[2], hi.x) + dLon, n = std::min(bb[3], hi.y) + dLat;
    return {frame.toLocal(w, s), frame.toLocal(e, s), frame.toLocal(e, n), frame.toLocal(w, n)};
}

Result<BuiltPack> buildPackImpl(SourceData data, const Settings &s, const Progress &progress,
                                const TerrainGrid *terrain, const Split &split) {
    BuiltPack out;
    PackReport &rep = out.report;
    rep.read = data.stats;
    rep.buildings = data.buildings.size() - data.contextBuildings;
    rep.maxHeightM = s.maxHeightM;
    // Each rank of a split keeps its shards' footprints only (split/Split.h).
    keepOwnShards(data, split);
    if (s.bboxDeg) data.cutRingM = cutRing(data, *s.bboxDeg);
    {
        Timer t(rep.stages, progress, "sea from coastlines");
        std::vector<Polygon> sea = seaFromCoastline(data);
        rep.seaPolygons = std::uint32_t(sea.size());
        for (Polygon &p : sea)
            data.areas.push_back({0, std::move(p), AreaClass::Water, ""});
        if (!sea.empty()) // the sea's edge draws the coast: the line stays a cell barrier only
            for (Road &r : data.roads)
                if (r.styleClass == kCoastlineStyle) r.drawn = false;
    }
    // Before a rank keeps only its own lines: every rank sees every water area here.
    std::vector<std::uint8_t> edge = edgeWater(data);
    // A rank other than 0 keeps its own lines; windows borrow the rest (split/Lines.cpp).
    keepOwnLinework(data, s, split);
    Generalization g;
    {
        const std::string stage = "cells, aggregation and landmarks";
        Timer t(rep.stages, progress, stage);
        g = generalize(data, s, split, [&](double f) {
            if (progress) progress(stage, f);
        });
        if (split.size() > 1) releaseBlockShapes(g, data, split, false); // others mesh them
    }
    Scene scene;
    {
        Timer t(rep.stages, progress, "geometry");
        scene = buildScene(data, g, s, split);
        releaseBlockShapes(g, data, split, true); // meshed
        if (terrain) {
            drapeOnTerrain(scene, *terrain);
            shareItemSummaries(scene, split);
        }
    }
    TileSet tiles;
    {
        Timer t(rep.stages, progress, "tiles (Draco + glTF)");
        // Each item once, in the tiles of its LOA span; spans in (first, last) order, so each
        // LOA's record lists the tiles that start at it.
        Spans spans;
        for (ItemMesh &m : scene.items)
            spans[{m.firstLoa, m.lastLoa}].push_back(&m);
        spansOfRank0(spans, split); // a span may hold no item another rank made
        for (std::uint32_t loa = 0; loa < scene.loaCount; ++loa) {
            pack::LoaInfo info;
            info.index = loa;
            info.itemCount = scene.loaItemCounts[loa];
            info.rangeM = loaRange(scene.scale, loa);
            info.firstTile = static_cast<std::uint32_t>(tiles.entries.size());
            for (const auto &[span, items] : spans) {
                if (span.first != loa) continue;
                // Plan quantum: a quarter of the first LOA's pixel tolerance, and no finer than
                // what adds 1 % to the source's positional error (LOA0: 49 cm for OSM).
                const double quantum =
                    std::max({s.prismQuantumM, kQuantumPerAccuracy * data.positionAccuracyM,
                              0.25 * toleranceOf(scene.scale, span.first, s)});
                if (auto r = tileSpan(items, span.first, span.second, data.boundsM, s, tiles,
                                      std::round(quantum * 1e6) / 1e6, split);
                    !r)
                    return tl::unexpected(r.error());
            }
            info.tileCount = static_cast<std::uint32_t>(tiles.entries.size()) - info.firstTile;
            if (progress)
                progress("tiles (Draco + glTF)", double(loa + 1) / double(scene.loaCount));
            out.manifest.loas.push_back(info);
        }
        // What a view at each LOA draws and downloads (rank 0 holds every item).
        rep.perLoa.assign(scene.loaCount, {});
        for (const ItemMesh &m : scene.items)
            for (std::uint32_t k = m.firstLoa; k <= m.lastLoa && k < scene.loaCount; ++k)
                rep.perLoa[k].items++;
        for (std::size_t i = 0; i < tiles.entries.size(); ++i)
            for (std::uint32_t k = tiles.entries[i].loa; k <= tiles.entries[i].lastLoa; ++k) {
                rep.perLoa[k].triangles += tiles.entries[i].triangleCount;
                rep.perLoa[k].bytes += tiles.blobs[i].size();
                if (k == tiles.entries[i].loa) rep.perLoa[k].storedBytes += tiles.blobs[i].size();
            }
    }
    if (terrain) {
        Timer t(rep.stages, progress, "terrain tiles");
        const std::uint32_t next = scene.nextFeatureId;
        const std::array<float, 4> box = {
            float(terrain->x0), float(terrain->y0),
            float(terrain->x0 + (terrain->nx - 1) * terrain->spacingM),
            float(terrain->y0 + (terrain->ny - 1) * terrain->spacingM)};
        for (std::uint32_t k = 0; k < 2; ++k) {
            pack::Feature f;
            f.id = next + k;
            f.kind = pack::FeatureKind::Terrain;
            f.styleClass = std::uint8_t(k); // 1 = skirt
            f.boundsM = box;
            f.heightM = terrain->maxM;
            f.baseM = terrain->minM;
            scene.features.push_back(f);
        }
        auto added = tileTerrain(*terrain, next, next + 1, s, tiles, split);
        if (!added) return tl::unexpected(added.error());
        out.manifest.terrain.present = true;
        out.manifest.terrain.minM = terrain->minM;
        out.manifest.terrain.maxM = terrain->maxM;
        out.manifest.terrain.boundsM = box;
        out.manifest.terrain.tileCount = *added;
        rep.terrainTiles = *added;
        rep.terrainVoidsFilled = terrain->voidsFilled;
    }
    out.manifest.origin.latDeg = data.originLatDeg;
    out.manifest.origin.lonDeg = data.originLonDeg;
    out.manifest.origin.boundsM = data.boundsM;
    out.manifest.tiles = std::move(tiles.entries);
    out.manifest.edgeWater = std::move(edge);
    if (split.rank() == 0) { // it writes the pack, and holds the whole feature table
        Timer t(rep.stages, progress, "road network");
        out.manifest.roads = buildRoadNetwork(data, scene.features, terrain, s.bboxDeg.has_value());
    }
    out.manifest.features = std::move(scene.features);
    // With --labels off the charset is still made: the attribution is drawn from it.
    {
        Timer t(rep.stages, progress, "labels (shaping, glyph atlas)");
        auto labels = buildLabels(data, scene.landmarks, out.manifest.roads, s, terrain, split);
        if (!labels) return tl::unexpected(labels.error());
        for (const pack::Label &l : labels->labels)
            if (std::size_t(l.kind) < rep.labelsPerKind.size())
                rep.labelsPerKind[std::size_t(l.kind)]++;
        rep.atlasGlyphs = std::uint32_t(labels->atlas.glyphs.size());
        rep.labelsCut = std::uint32_t(labels->stats.cut);
        rep.labelsCleaned = std::uint32_t(labels->stats.cleaned);
        rep.fallbackGlyphs = std::uint32_t(labels->stats.fallbackGlyphs);
        rep.missingGlyphs = std::uint32_t(labels->stats.missingGlyphs);
        out.manifest.labels = std::move(labels->labels);
        out.manifest.glyphs = std::move(labels->atlas);
        out.manifest.pois = std::move(labels->pois);
        rep.pois = std::uint32_t(out.manifest.pois.size());
    }
    // The notices the map must show: the inputs' (OSM, the 3D model), the DEM's, the icon
    // font's where icons are drawn, then --attribution's.
    for (const std::string &n : data.attribution)
        out.manifest.attribution.push_back({n, true});
    if (terrain && !terrain->attribution.empty())
        out.manifest.attribution.push_back({terrain->attribution, true});
    for (const std::string &n : s.attribution)
        out.manifest.attribution.push_back({n, true});
    // The icon font's licence (SIL OFL) asks for no credit on the map: listed, not drawn.
    if (!out.manifest.pois.empty()) out.manifest.attribution.push_back({kIconFontNotice, false});
    out.manifest.landmarks = std::move(scene.landmarks);
    out.blobs = std::move(tiles.blobs);

    rep.tiles = static_cast<std::uint32_t>(out.blobs.size());
    for (const auto &b : out.blobs)
        rep.bytes += b.size();
    rep.itemsPerLoa = scene.loaItemCounts;
    rep.failedPolygons = scene.failedPolygons;
    rep.warnings = g.warnings;
    rep.loaEdgesM = g.scale.edgesM;
    rep.loaTypicalSizeM = g.scale.typicalSizeM;
    rep.warnings.insert(rep.warnings.end(), scene.warnings.begin(), scene.warnings.end());
    for (const LoaLevel &l : g.cellLoas) {
        std::uint32_t blocks = 0;
        for (const Cell &c : l.cells)
            blocks += c.block ? 1 : 0;
        rep.cellsPerLoa.push_back(blocks);
        rep.buildingsPerCell.push_back(blocks ? double(buildingCount(data, split)) / blocks : 0.0);
        rep.volumeErrorBefore.push_back(l.volumeErrorBefore);
        rep.volumeErrorAfter.push_back(l.volumeErrorAfter);
        rep.cellWindowsPerLoa.push_back(l.cellWindows);
    }
    for (const LandmarkInfo &l : g.landmarks) {
        if (rep.landmarksPerLevel.size() <= l.level) rep.landmarksPerLevel.resize(l.level + 1, 0);
        for (std::uint32_t k = 0; k <= l.level; ++k)
            rep.landmarksPerLevel[k]++;
    }
    return out;
}

} // namespace

Result<BuiltPack> buildPackFromData(SourceData data, const Settings &s, const Progress &progress,
                                    const Split &split) {
    return buildPackImpl(std::move(data), s, progress, nullptr, split);
}

Result<BuiltPack> buildPackWithTerrain(SourceData data, const Settings &s, const Progress &progress,
                                       const Split &split) {
    if (s.demPath.empty()) return buildPackImpl(std::move(data), s, progress, nullptr, split);
    std::vector<StageTime> times;
    TerrainGrid grid;
    {
        Timer t(times, progress, "read DEM");
        const LocalFrame frame(data.originLatDeg, data.originLonDeg);
        auto g = readDem(s.demPath, frame, data.boundsM, s.terrainSpacingM);
        if (!g) return tl::unexpected(g.error());
        grid = std::move(*g);
    }
    auto built = buildPackImpl(std::move(data), s, progress, &grid, split);
    if (built)
        built->report.stages.insert(built->report.stages.begin(), times.begin(), times.end());
    return built;
}

Result<PackReport> buildPack(const std::string &input, const std::string &output, const Settings &s,
                             const Progress &progress, const Split &split) {
    std::vector<StageTime> readTime;
    SourceData data;
    if (!input.empty()) {
        Timer t(readTime, progress, "read input");
        auto d = readSource(input, s);
        if (!d) return tl::unexpected(d.error());
        if (!s.osmLinework.empty())
            if (auto l = addOsmLinework(*d, s.osmLinework, s); !l) return tl::unexpected(l.error());
        data = std::move(*d);
    } else {
        // Terrain only: the area is the bbox, else the DEM's extent.
        if (s.demPath.empty())
            return fail(ErrorCode::InvalidArgument,
                        "nothing to pack: give an OSM file and/or --dem");
        std::array<double, 4> box{};
        if (s.bboxDeg) {
            box = *s.bboxDeg;
        } else {
            auto e = demExtentDeg(s.demPath);
            if (!e) return tl::unexpected(e.error());
            box = *e;
        }
        data.originLonDeg = 0.5 * (box[0] + box[2]);
        data.originLatDeg = 0.5 * (box[1] + box[3]);
        const LocalFrame frame(data.originLatDeg, data.originLonDeg);
        const glm::dvec2 sw = frame.toLocal(box[0], box[1]), ne = frame.toLocal(box[2], box[3]);
        data.boundsM = {sw.x, sw.y, ne.x, ne.y};
    }
    auto built = buildPackWithTerrain(std::move(data), s, progress, split);
    if (!built) return tl::unexpected(built.error());
    if (split.rank() == 0) { // the others hold the same pack
        Timer t(built->report.stages, progress, "write pack");
        if (auto w = pack::writePack(output, built->manifest, built->blobs); !w)
            return tl::unexpected(w.error());
    }
    built->report.stages.insert(built->report.stages.begin(), readTime.begin(), readTime.end());
    return built->report;
}

std::string PackReport::toJson() const {
    nlohmann::ordered_json o;
    o["buildings_read"] = read.buildingsRead;
    o["buildings"] = buildings;
    o["defaulted_heights"] = read.buildingsDefaultedHeight;
    o["skipped"] = read.skipped;
    o["repaired"] = read.repaired;
    o["max_height_m"] = maxHeightM;
    o["roads"] = read.roads;
    o["areas"] = read.areas;
    o["items_per_loa"] = itemsPerLoa;
    o["cells_per_loa"] = cellsPerLoa;
    o["loa_edges_m"] = loaEdgesM;
    o["loa_typical_size_m"] = loaTypicalSizeM;
    o["buildings_per_cell"] = buildingsPerCell;
    o["volume_error_before"] = volumeErrorBefore;
    o["volume_error_after"] = volumeErrorAfter;
    if (!quality.empty()) {
        o["quality"] = nlohmann::ordered_json::array();
        for (const pack::LoaQuality &q : quality)
            o["quality"].push_back({{"loa", q.loa},
                                    {"blocks", q.blocks},
                                    {"volume_error", q.volumeError},
                                    {"hausdorff_mean_m", q.hausdorffMeanM},
                                    {"hausdorff_p95_m", q.hausdorffP95M}});
    }
    o["cell_windows_per_loa"] = cellWindowsPerLoa;
    o["landmarks_per_level"] = landmarksPerLevel;
    o["per_loa"] = nlohmann::ordered_json::array();
    for (const auto &l : perLoa)
        o["per_loa"].push_back({{"items", l.items},
                                {"triangles", l.triangles},
                                {"bytes", l.bytes},
                                {"stored_bytes", l.storedBytes}});
    o["tiles"] = tiles;
    o["tile_bytes"] = bytes;
    o["terrain_tiles"] = terrainTiles;
    o["sea_polygons"] = seaPolygons;
    o["terrain_voids_filled"] = terrainVoidsFilled;
    o["labels"] = {{"road", labelsPerKind[0]},
                   {"landmark", labelsPerKind[1]},
                   {"place", labelsPerKind[2]},
                   {"water", labelsPerKind[3]},
                   {"poi", labelsPerKind[5]},
                   {"atlas_glyphs", atlasGlyphs},
                   {"cut", labelsCut},
                   {"cleaned", labelsCleaned},
                   {"fallback_glyphs", fallbackGlyphs},
                   {"missing_glyphs", missingGlyphs}};
    o["failed_polygons"] = failedPolygons;
    o["warnings"] = warnings;
    o["stages_s"] = nlohmann::ordered_json::object();
    for (const auto &st : stages)
        o["stages_s"][st.name] = st.seconds;
    // Names and warnings come from the input: bytes that are not UTF-8 are replaced, not fatal.
    return o.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

} // namespace loamap::prep
