// SPDX-License-Identifier: MIT
// How closely a pack's blocks stand for their buildings, per LOA, measured from the pack itself
// (so the same for any thread or rank count that made it): the volume error and the positional
// accuracy, the Hausdorff distance between each block and the union of the buildings it
// generalizes. loamap-inspect --json and loamap-pack --report print it. Part of loamap_codec
// (it decodes the tiles), not of the app API.
#pragma once

#include <loamap/Result.h>
#include <loamap/pack/PackReader.h>

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace loamap::pack {

using Triangle2 = std::array<glm::vec2, 3>;

/** The Hausdorff distance (m) between two unions of triangles in plan, on a raster of about
 *  `cells` cells along the longer side of their box (at least 0.25 m a cell): the larger of the
 *  farthest point of either from the other. 0 when either is empty. */
double hausdorffM(std::span<const Triangle2> a, std::span<const Triangle2> b, int cells = 400);

struct LoaQuality {
    std::uint32_t loa = 0;
    std::uint32_t blocks = 0;  ///< blocks measured: those generalizing at least one building
    double volumeError = 0.0;  ///< |sum of block volumes - buildings' volumes| / buildings'
    double hausdorffMeanM = 0; ///< the blocks' Hausdorff distances to their buildings: mean
    double hausdorffP95M = 0;  ///< ... and 95th percentile
};

/** Per block LOA (1..): its blocks' roofs (faces turned up) against the roofs of the buildings
 *  whose generalizes-to chain reaches them (landmarks, cut out of the blocks, left out), from
 *  the decoded tiles and the feature table; volumes are roof area times height. */
Result<std::vector<LoaQuality>> measureQuality(const PackReader &pack);

} // namespace loamap::pack
