// SPDX-License-Identifier: MIT
// The one function of the LOAMAP_prisms layout (Format.h) that is not bytes: the hash noise
// that raises the roof vertices of woods, shared by the preprocessor (its mesh path) and the
// runtime's decoder, so both draw the same foliage.
#pragma once

#include <cmath>
#include <cstdint>

namespace loamap::pack {

/** Deterministic noise in [0, 1) from a position (metres), on a 10 cm lattice. */
inline float prismNoise(float x, float y) {
    std::uint32_t h = 0x5EEDu ^ (std::uint32_t(std::lround(x * 10.0f)) * 0x9E3779B1u) ^
                      (std::uint32_t(std::lround(y * 10.0f)) * 0x85EBCA77u);
    h ^= h >> 15, h *= 0x2C1B3C6Du, h ^= h >> 12, h *= 0x297A2D39u, h ^= h >> 15;
    return float(h & 0xFFFFFF) / float(0x1000000);
}

} // namespace loamap::pack
