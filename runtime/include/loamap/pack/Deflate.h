// SPDX-License-Identifier: MIT
// zlib streams inside a pack (a deflated manifest, LOAMAP_prisms tiles): the writer's deflate
// and the reader's bounded inflate.
#pragma once

#include <loamap/Result.h>

#include <cstdint>
#include <span>
#include <vector>

namespace loamap::pack {

/** zlib stream of `bytes` at the best compression level. */
std::vector<std::uint8_t> deflateBytes(std::span<const std::uint8_t> bytes);

/** Inflates a zlib stream that must hold exactly `expectedSize` bytes (checked before and
 *  while inflating, so a hostile stream cannot allocate more). BadFormat otherwise. */
Result<std::vector<std::uint8_t>> inflateBytes(std::span<const std::uint8_t> stream,
                                               std::size_t expectedSize);

} // namespace loamap::pack
