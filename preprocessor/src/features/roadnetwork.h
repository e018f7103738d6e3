// SPDX-License-Identifier: MIT
// The pack's road network (routing graph) from the highways.
#pragma once

#include "model/model.h"

#include <loamap/pack/Manifest.h>

#include <vector>

namespace loamap::prep {

/** The pack's road network: the highways (style class 0..5) cut to the extent, junctions
 *  where ways share a node, each with the LOAs that draw its features (`features`), and the
 *  ground under each node when there is `terrain`. `crossings` (a pack cut from a larger input
 *  with --bbox): a way leaving the extent keeps its first node beyond it, so that the networks of
 *  neighbouring packs share the nodes of the segments across the cut and join there. */
struct TerrainGrid;
pack::RoadNetwork buildRoadNetwork(const SourceData &data,
                                   const std::vector<pack::Feature> &features,
                                   const TerrainGrid *terrain = nullptr, bool crossings = false);

} // namespace loamap::prep
