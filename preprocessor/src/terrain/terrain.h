// SPDX-License-Identifier: MIT
// Terrain tiles: a quadtree of grid meshes with LODs (thesis ch. 5 input).
#pragma once

#include "features/scene.h"
#include "io/DemReader.h"
#include "tiles/tiles.h"

namespace loamap::prep {

inline constexpr int kTerrainTileCells =
    pack::kTerrainTileCells; ///< cells per tile side at every LOD

/**
 * Appends terrain tiles (loa = kTerrainLoa, level = LOD, 0 = coarsest) to `out`: each tile
 * 64 x 64 cells of the grid sampled every 2^(levels-1-level) nodes, normals from the full
 * grid, and skirts (vertical strips 2 cells deep at the border, feature `skirtId`) so LODs
 * meet without visible cracks. Returns the number of tiles added. The tiles are made on
 * `settings.threads` threads; on a split each by one rank, in turn, and the bytes go to rank 0,
 * which writes the pack (the other ranks get the entries and empty blobs, as from tileSpan).
 */
Result<std::uint32_t> tileTerrain(const TerrainGrid &grid, std::uint32_t terrainId,
                                  std::uint32_t skirtId, const Settings &settings, TileSet &out,
                                  const Split &split);

/** Moves every item onto the terrain: buildings, blocks and landmarks by the lowest ground
 *  under their footprint, roads and areas vertex by vertex. Sets each feature's baseM to its
 *  ground height. */
void drapeOnTerrain(Scene &scene, const TerrainGrid &grid);

} // namespace loamap::prep
