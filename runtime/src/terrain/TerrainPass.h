// SPDX-License-Identifier: MIT
// Draws the selected terrain tiles, smooth or stepped (thesis ch. 5), with the terrain
// uniforms from TerrainOptions and MapStyle. The frame and bend blocks are bound by the caller.
#pragma once

#include "gl/Draw.h"
#include "gl/Objects.h"
#include "terrain/DrapeTexture.h"
#include "terrain/LensMask.h"
#include "terrain/SteppedTiles.h"

#include <loamap/Isocontours.h>
#include <loamap/MapRenderer.h>

#include <vector>

namespace loamap {

/** A point on an index contour of the stepped terrain, to be labelled with its altitude. */
struct ContourLabelAnchor {
    std::uint32_t id = 0; ///< stable across frames (tile and anchor)
    glm::vec3 pointEnu{0.0f};
    float valueM = 0.0f;
};

/** The isovalues the options ask for over the pack's terrain range. */
Isovalues isovaluesFor(const pack::TerrainInfo &terrain, const TerrainOptions &options);

class TerrainPass {
  public:
    struct Tile {
        std::uint32_t index;
        const GpuTile *gpu;
    };
    /** Draws `tiles` with `program` (colour, id or the sun's depth), adding to `stats`;
     *  `drape`, when given, is painted on the surface. `state`: two-sided, or the shadow
     *  casters' state. */
    void draw(const gl::Program &program, const std::vector<Tile> &tiles,
              const pack::TerrainInfo &terrain, const TerrainOptions &options,
              const MapStyle &style, FrameStats &stats, const DrapeTexture *drape = nullptr,
              gl::PassState state = gl::PassState::TwoSided);
    void releaseMeshes() { mStepped.clear(); }
    /** The altitude label anchors of the stepped tiles drawn last (ids: tile and anchor). */
    const std::vector<ContourLabelAnchor> &contourAnchors() const noexcept { return mAnchors; }

  private:
    SteppedTiles mStepped;
    std::vector<ContourLabelAnchor> mAnchors;
    LensMask mLens;
};

} // namespace loamap
