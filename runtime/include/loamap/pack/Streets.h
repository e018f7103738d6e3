// SPDX-License-Identifier: MIT
// A street label's centreline from the network roads it is made of (the road runs of LABL):
// what the pack's reader makes of them, and what the preprocessor makes before it writes them.
#pragma once

#include <loamap/pack/Manifest.h>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace loamap::pack {

/** Appends to `points` the nodes of the roads `runs` names (RoadNetwork::roads indices,
 *  kLabelRoadReversed where walked against the road's points), a point equal to the one before
 *  once, z the node's height (0 without heights); each point taken from `budget`. False when a
 *  run names a road or a node that is not there, or the points pass kMaxLabelPoints or the
 *  budget. */
bool streetPoints(const RoadNetwork &network, std::span<const std::uint32_t> runs,
                  std::vector<std::array<float, 3>> &points, std::uint64_t &budget);

} // namespace loamap::pack
