// SPDX-License-Identifier: MIT
#pragma once

#include <loamap/Result.h>
#include <loamap/pack/Manifest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace loamap::pack {

/**
 * Serializes a pack into bytes: header, manifest, then the tile blobs in order.
 * `manifest.tiles[i]` describes `blobs[i]`; its offset, size and crc32 are filled in here.
 * Deterministic: identical input gives identical bytes.
 */
Result<std::vector<std::uint8_t>>
serializePack(Manifest manifest, const std::vector<std::vector<std::uint8_t>> &blobs);

/**
 * serializePack() then writes `path` through `path.tmp` and a rename, so a failure never
 * leaves half a file behind.
 */
Result<void> writePack(const std::string &path, const Manifest &manifest,
                       const std::vector<std::vector<std::uint8_t>> &blobs);

} // namespace loamap::pack
