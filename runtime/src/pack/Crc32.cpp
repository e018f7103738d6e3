// SPDX-License-Identifier: MIT
#include <loamap/pack/Manifest.h>

#include <array>

namespace loamap::pack {

namespace {

// Table for the reflected IEEE polynomial 0xEDB88320 (the one zlib and PNG use). Written
// out here because the runtime may not link zlib (phone builds keep dependencies minimal).
constexpr std::array<std::uint32_t, 256> makeTable() {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t c = i;
        for (int k = 0; k < 8; ++k)
            c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        t[i] = c;
    }
    return t;
}
constexpr auto kTable = makeTable();

} // namespace

std::uint32_t crc32(const void *data, std::size_t size, std::uint32_t seed) noexcept {
    std::uint32_t c = seed ^ 0xFFFFFFFFu;
    const auto *p = static_cast<const std::uint8_t *>(data);
    for (std::size_t i = 0; i < size; ++i)
        c = kTable[(c ^ p[i]) & 0xFF] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}

} // namespace loamap::pack
