// SPDX-License-Identifier: MIT
// The ROAD section (layout in Format.h): the road network as varints, which compress well in
// the manifest (a road's points are close, a junction is a short reference back).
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
