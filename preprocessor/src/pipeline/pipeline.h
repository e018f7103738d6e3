// SPDX-License-Identifier: MIT
#pragma once

#include "features/scene.h"
#include "model/model.h"
#include "split/Split.h"
#include "tiles/tiles.h"

#include <loamap/pack/Quality.h>

#include <array>
#include <functional>
#include <string>

namespace loamap::prep {

struct StageTime {
    std::string name;
    double seconds = 0.0;
    double peakMiB =
        0.0; ///< the stage's peak RSS where measured (LOAMAP_STAGE_PEAKS=1: diag/RssPeaks.h)
};

/** Everything loamap-pack reports (stderr summary and --report JSON). */
struct PackReport {
    ReadStats read;
    std::vector<std::uint32_t> cellsPerLoa; ///< LOA1.. (blocks with geometry)
    std::vector<std::uint32_t> itemsPerLoa; ///< LOA0..
    std::vector<double> buildingsPerCell;   ///< mean, per cell LOA
    std::vector<double> volumeErrorBefore, volumeErrorAfter;
    /** Per block LOA, measured from the written pack (loamap-pack --report only): the volume
     *  error and the blocks' Hausdorff distances to their buildings (loamap/pack/Quality.h). */
    std::vector<pack::LoaQuality> quality;
    std::vector<std::uint32_t> cellWindowsPerLoa; ///< per cell LOA; 0: over the whole extent
    std::vector<std::uint32_t> landmarksPerLevel;
    /** What a view at each LOA draws: items, triangles, tile bytes (shared tiles counted in
     *  every LOA of their span), and the bytes of the tiles that start at it. */
    struct LoaCost {
        std::uint64_t items = 0, triangles = 0, bytes = 0, storedBytes = 0;
    };
    std::vector<LoaCost> perLoa;
    std::vector<StageTime> stages;
    std::uint32_t tiles = 0;
    std::uint64_t bytes = 0;
    std::size_t buildings = 0;
    std::uint32_t terrainTiles = 0;
    std::size_t terrainVoidsFilled = 0;
    std::vector<double> loaEdgesM;       ///< where each LOA takes over (LoaScale)
    std::vector<double> loaTypicalSizeM; ///< the typical element each edge came from
    std::uint32_t seaPolygons = 0;       ///< sea faces made from coastlines (water areas)
    /** Labels: candidates by kind (road, landmark, place, water), glyphs in the
     *  atlas, strings cut or cleaned, glyphs from the fallback font, glyphs in no font. */
    std::array<std::uint32_t, pack::kLabelKindCount> labelsPerKind{};
    std::uint32_t pois = 0;
    std::uint32_t atlasGlyphs = 0;
    std::uint32_t labelsCut = 0, labelsCleaned = 0, fallbackGlyphs = 0, missingGlyphs = 0;
    double maxHeightM = 0.0;           ///< the plausibility bound heights were checked against
    std::uint32_t failedPolygons = 0;  ///< faces CGAL could not triangulate (walls kept)
    std::vector<std::string> warnings; ///< what was worked around, one line each
    std::string toJson() const;
};

/** Progress of a stage: called with fraction 0 when it starts, then with fractions in (0, 1]
 *  on long stages (drawn as a bar by loamap-pack). */
using Progress = std::function<void(const std::string &stage, double fraction)>;

/** Reads `input`, generalizes and writes the pack to `output` (temp file + rename). With the
 *  ranks of an MPI job as `split`, every rank calls it alike and rank 0 writes the pack: the
 *  same bytes as one process. */
Result<PackReport> buildPack(const std::string &input, const std::string &output,
                             const Settings &settings, const Progress &progress,
                             const Split &split = Split::local());

/** The pack in memory (for tests): manifest and blobs. */
struct BuiltPack {
    pack::Manifest manifest;
    std::vector<std::vector<std::uint8_t>> blobs;
    PackReport report;
};
Result<BuiltPack> buildPackFromData(SourceData data, const Settings &settings,
                                    const Progress &progress, const Split &split = Split::local());

/** Like buildPackFromData, with terrain from `settings.demPath` resampled over the data's
 *  bounds (an empty SourceData with only boundsM and origin set gives a terrain-only pack). */
Result<BuiltPack> buildPackWithTerrain(SourceData data, const Settings &settings,
                                       const Progress &progress,
                                       const Split &split = Split::local());

} // namespace loamap::prep
