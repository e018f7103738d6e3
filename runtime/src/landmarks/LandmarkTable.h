// SPDX-License-Identifier: MIT
// Task-adaptive landmarks (thesis 4.1): the table the frame selects from is the
// pack's with the task's say on each landmark (weight, interval, off) and, with a route, the
// landmarks at its decision points ranked above all others. Pure (no GL).
#pragma once

#include <loamap/MapOptions.h>
#include <loamap/pack/Manifest.h>

#include <glm/glm.hpp>

#include <span>
#include <vector>

namespace loamap {

struct LandmarkTable {
    std::vector<pack::Landmark> landmarks; ///< the enabled ones, in pack order
    std::vector<float> groundM;            ///< the ground under each
};

/** Applies `options.overrides` (later ones win) and boosts every landmark whose footprint
 *  comes within `options.routeTurnBoostM` of one of `turnsM` above the heaviest unboosted
 *  one, keeping the order among the boosted. `groundM`: one per pack landmark (may be
 *  empty: 0). */
LandmarkTable taskLandmarks(const std::vector<pack::Landmark> &landmarks,
                            std::span<const float> groundM, const LandmarkOptions &options,
                            std::span<const glm::dvec2> turnsM);

} // namespace loamap
