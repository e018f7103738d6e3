// SPDX-License-Identifier: MIT
// The glTF 2.0 binary container (GLB): a 12-byte header, a JSON chunk and an optional BIN chunk,
// each padded to 4 bytes. Written once here for every GLB the tree writes (the preprocessor's
// tiles, loamap-inspect's plain export); read by the runtime's codec/GlbContainer. For the tree
// only, never installed.
#pragma once

#include <loamap/pack/Bytes.h>

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace loamap::pack {

inline constexpr std::uint32_t kGlbMagic = 0x46546C67;     ///< "glTF"
inline constexpr std::uint32_t kGlbVersion = 2;            ///< glTF 2.0
inline constexpr std::uint32_t kGlbChunkJson = 0x4E4F534A; ///< "JSON"
inline constexpr std::uint32_t kGlbChunkBin = 0x004E4942;  ///< "BIN\0"

/**
 * The GLB around the glTF document `json` and the binary buffer `bin`, little-endian: the JSON
 * chunk padded with spaces, then, when `bin` is not empty, the BIN chunk padded with zeros (the
 * common layout, tinygltf's among others).
 */
inline std::vector<std::uint8_t> writeGlb(std::string_view json,
                                          std::span<const std::uint8_t> bin) {
    const auto padded = [](std::size_t n) { return (n + 3) & ~std::size_t(3); };
    const std::size_t jsonBytes = padded(json.size()), binBytes = padded(bin.size());
    const std::size_t total = 12 + 8 + jsonBytes + (bin.empty() ? 0 : 8 + binBytes);
    ByteWriter out;
    out.bytes().reserve(total);
    out.put(kGlbMagic);
    out.put(kGlbVersion);
    out.put(std::uint32_t(total));
    out.put(std::uint32_t(jsonBytes));
    out.put(kGlbChunkJson);
    out.putBytes(json.data(), json.size());
    out.bytes().resize(out.size() + jsonBytes - json.size(), ' ');
    if (!bin.empty()) {
        out.put(std::uint32_t(binBytes));
        out.put(kGlbChunkBin);
        out.putBytes(bin.data(), bin.size());
        out.bytes().resize(out.size() + binBytes - bin.size(), 0);
    }
    return std::move(out.bytes());
}

} // namespace loamap::pack
