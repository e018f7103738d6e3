// SPDX-License-Identifier: MIT
// The ROAD section (layout in Format.h): the road network as varints, which the deflated
// manifest compresses well (consecutive nodes are close, node indices mostly step by one).
#pragma once

#include <loamap/Result.h>
#include <loamap/pack/Manifest.h>

#include <span>
#include <vector>

namespace loamap::pack {

std::vector<std::uint8_t> encodeRoadNetwork(const RoadNetwork &network);

/** Decodes `count` roads. Checks the bytes, the limits and every node index; PackReader
 *  checks the LOAs against the pack's. */
Result<RoadNetwork> decodeRoadNetwork(std::span<const std::uint8_t> payload, std::uint32_t count);

} // namespace loamap::pack
