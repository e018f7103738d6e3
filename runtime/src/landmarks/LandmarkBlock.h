// SPDX-License-Identifier: MIT
// C++ mirror of the std140 LandmarkBlock in shaders_es/chunks/landmark_block.glsl.
#pragma once

#include <cstdint>

namespace loamap {

inline constexpr int kMaxLandmarks = 64; // LOAMAP_MAX_LANDMARKS

struct alignas(16) LandmarkBlock {
    float centre[kMaxLandmarks][4]; // offset 0:    displaced centre x, y, radius, scale
    float origin[kMaxLandmarks][4]; // offset 1024: feature id, undisplaced centre x, y, 0
    std::int32_t count[4];          // offset 2048: count, clip blocks
    float params[4];                // offset 2064: zeta
};
static_assert(sizeof(LandmarkBlock) == 2080, "std140 layout of LandmarkBlock");

} // namespace loamap
