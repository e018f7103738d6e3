// SPDX-License-Identifier: MIT
// Draws the city tiles of the LOAs in view (thesis 3.9.3): an opaque pass front to back, then,
// in the alpha transition, the translucent fragments of tiles in a blend zone back to front
// without depth writes. The frame, LOA, bend and landmark blocks are bound by the caller.
#pragma once

#include "gl/Objects.h"
#include "lens/LensWeights.h"
#include "loa/LoaSelection.h"
#include "scene/FeatureTable.h"
#include "scene/TileCache.h"

#include <loamap/MapRenderer.h>

#include <span>
#include <vector>

namespace loamap {

struct CityDraw {
    std::uint32_t tile;
    std::uint32_t loa, lastLoa; ///< the tile's LOA span
    double nearM, farM;
    const GpuTile *gpu;
    /** What this frame draws of it: its feature runs (each from the version chosen for that
     *  feature), or, without runs, the index range drawn whole. */
    std::span<const FeatureRun> runs;
    IndexRange whole;
};

/** The textures and style every city program reads. */
struct CityInputs {
    const gl::Texture *features = nullptr;
    const gl::Texture *deform = nullptr;
    const MapStyle *style = nullptr;
    std::uint32_t kindMask = ~0u;              ///< bit k: draw features of kind k
    const gl::Texture *lensFields = nullptr;   ///< the lenses' distance fields (lens/LensStack.h)
    const gl::Texture *featureState = nullptr; ///< this frame's LOA state (FeatureStatePass)
    /** The blocks enlarged landmarks' zones clip (ascending ids): their floors are drawn. */
    std::vector<std::uint32_t> floorBlocks;
};

/** How the city's features are weighed this frame, so that each pass draws only the index
 *  ranges of the features it shows (scene/FeatureRanges.h). */
struct CityWeights {
    const FeatureTable *features = nullptr; ///< null: whole tiles, the vertex stage culls
    glm::dvec3 eyeEnu{0.0}; ///< where LOA distances are measured from (eye or focus)
    float snap = 0.0f;      ///< 0 cross-fade .. 1 only the dominant LOA
    /** Lens regions: tiles meeting one take part in the translucent pass, and are drawn
     *  whole in both passes unless `lensWeights` weighs the lenses per feature on the CPU. */
    std::span<const LensRegion> lenses;
    LensWeights *lensWeights = nullptr; ///< lenses cut per feature: the CPU twin
    Bend bend{}; ///< the frame's bend: its far ground snaps to one LOA (loa::bentSnap)
};

/** Sets the per-program uniforms of a city program (style, textures). */
void setCityUniforms(const gl::Program &program, const CityInputs &inputs);

/** The city's colour programs: `cut` applies lenses cut per fragment and landmark zones per
 *  pixel (it may discard); `plain` draws the rest with early depth rejection intact. */
struct CityPrograms {
    const gl::Program &plain, &cut;
    /** The blocks' floors where a zone clips them (null: `cut`): plain, with the floors. */
    const gl::Program *floor = nullptr;
};

/** Opaque pass then (alpha transition, not snapped) the translucent pass, into `stats`. */
void drawCity(const CityPrograms &programs, std::vector<CityDraw> tiles,
              const pack::Manifest &manifest, const LoaOptions &options, const CityInputs &inputs,
              const CityWeights &weights, FrameStats &stats);

/** Into the sun's depth map (the caller binds its target and depth state): the features of
 *  `inputs.kindMask` at half their contribution or more, as the id pass shows them; `cut`
 *  (whose fragment stage applies per-pixel lenses and landmark zones) for the tiles that need
 *  it, `plain` (depth only) for the rest. */
void drawCityCasters(const gl::Program &plain, const gl::Program &cut,
                     const std::vector<CityDraw> &tiles, const pack::Manifest &manifest,
                     const LoaOptions &options, const CityInputs &inputs,
                     const CityWeights &weights, FrameStats &stats);

/** The id pass: every tile once, opaque (map_ids discards fragments below half alpha). */
void drawCityIds(const gl::Program &program, const std::vector<CityDraw> &tiles,
                 const CityInputs &inputs, FrameStats &stats);

} // namespace loamap
