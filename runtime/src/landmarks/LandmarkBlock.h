// SPDX-License-Identifier: MIT
// C++ mirror of the std140 LandmarkBlock in shaders_es/chunks/landmark_block.glsl.
#pragma once

#include <cstdint>

namespace loamap {

inline constexpr int kMaxLandmarks = 64; // LOAMAP_MAX_LANDMARKS

struct alignas(16) LandmarkBlock {
    float centre[kMaxLandmarks][4]; // offset 0:    displaced centre x, y, radius, scale
    std::int32_t count[4];          // offset 1024: count, clip blocks
    float params[4];                // offset 1040: zeta
};
static_assert(sizeof(LandmarkBlock) == 1056, "std140 layout of LandmarkBlock");

} // namespace loamap
