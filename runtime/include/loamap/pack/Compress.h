// SPDX-License-Identifier: MIT
// The compressed streams inside a pack (the manifest, LOAMAP_prisms tiles): raw LZMA2
// (liblzma), whose literal and match coding leaves about a sixth less of the varint columns
// than zlib. The writer's compression and the reader's bounded decompression.
#pragma once

#include <loamap/Result.h>

#include <cstdint>
#include <span>
#include <vector>

namespace loamap::pack {

/** The LZMA2 dictionary of a stream of `size` bytes: the power of two that holds it, 4 KiB to
 *  8 MiB (so neither side allocates more than the stream needs). */
std::uint32_t lzmaDictionaryBytes(std::size_t size);

/** Raw LZMA2 stream of `bytes` (preset 6, pb 0, lzmaDictionaryBytes(bytes.size())). Empty
 *  only when out of memory. */
std::vector<std::uint8_t> compressBytes(std::span<const std::uint8_t> bytes);

/** Decompresses a raw LZMA2 stream that must hold exactly `expectedSize` bytes (the output is
 *  that size, so a hostile stream cannot allocate more). BadFormat otherwise. */
Result<std::vector<std::uint8_t>> decompressBytes(std::span<const std::uint8_t> stream,
                                                  std::size_t expectedSize);

} // namespace loamap::pack
