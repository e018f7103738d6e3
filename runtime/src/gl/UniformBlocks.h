// SPDX-License-Identifier: MIT
// C++ mirrors of the std140 uniform blocks shared by every program (shaders_es/chunks/
// frame_block.glsl, loa_block.glsl, bend_block.glsl, landmark_block.glsl). Offsets are
// static_asserted so a change on either side fails the build; ShaderProgramsGLTest checks the
// driver's offsets against these.
#pragma once

#include "Interface.h"

#include <cstddef>
#include <cstdint>

namespace loamap::gl {

/** FrameBlock: camera and light, uploaded once per frame. */
struct alignas(16) FrameBlock {
    float viewProj[16];     // offset 0:   mat4 u_viewProj (column-major)
    float eyeEnu[3];        // offset 64:  vec3 u_eyeEnu
    float pad0;             // offset 76
    float lightDirEnu[3];   // offset 80:  vec3 u_lightDirEnu (unit, towards the light)
    float ambient;          // offset 92:  float u_ambient
    float fog[4];           // offset 96:  vec4 u_fog (rgb colour, a: distance in m, 0 = none)
    float shadowMatrix[16]; // offset 112: mat4 u_shadowMatrix (ENU -> shadow map uvz)
    float shadow[4];        // offset 176: vec4 u_shadow (map strength, contact, offset m, 0)
    float shadowDisc[4];    // offset 192: vec4 u_shadowDisc (centre x, y, radius m, 0)
};
static_assert(offsetof(FrameBlock, eyeEnu) == 64 && offsetof(FrameBlock, lightDirEnu) == 80 &&
              offsetof(FrameBlock, ambient) == 92 && offsetof(FrameBlock, fog) == 96 &&
              offsetof(FrameBlock, shadowMatrix) == 112 && offsetof(FrameBlock, shadow) == 176 &&
              offsetof(FrameBlock, shadowDisc) == 192 && sizeof(FrameBlock) == 208);

/** LoaBlock: LOA validity ranges and the transition mode. */
struct alignas(16) LoaBlock {
    float range[LOAMAP_MAX_LOAS][4]; // offset 0:   vec4 u_loaRange[16]
    std::int32_t count;              // offset 256: int u_loaCount
    std::int32_t transition;         // offset 260: int u_transition (LOAMAP_LOA_TRANSITION_*)
    float snap;                      // offset 264: float u_snap (0 cross-fade .. 1 snapped)
    std::int32_t pad0;
    float reference[4]; // offset 272: vec4 u_loaReference (xyz: where distances start from)
};
static_assert(offsetof(LoaBlock, count) == 256 && offsetof(LoaBlock, transition) == 260 &&
              offsetof(LoaBlock, snap) == 264 && offsetof(LoaBlock, reference) == 272 &&
              sizeof(LoaBlock) == 288);

/** BendBlock: the non-linear view's curve. */
struct alignas(16) BendBlock {
    std::int32_t enabled; // offset 0:  int u_bendEnabled
    std::int32_t pad0[3];
    float origin[3]; // offset 16: vec3 u_bendOrigin
    float pad1;
    float forward[3]; // offset 32: vec3 u_bendForward
    float pad2;
    float params[4]; // offset 48: vec4 u_bendParams (s0, R, alpha, sigma)
};
static_assert(offsetof(BendBlock, origin) == 16 && offsetof(BendBlock, forward) == 32 &&
              offsetof(BendBlock, params) == 48 && sizeof(BendBlock) == 64);

/** LandmarkBlock: distortion zones for the fragment stage. */
struct alignas(16) LandmarkBlock {
    float centre[LOAMAP_MAX_LANDMARKS][4]; // offset 0:    displaced centre x, y, radius, scale
    std::int32_t count[4];                 // offset 1024: count, clip blocks
    float params[4];                       // offset 1040: zeta
};
static_assert(offsetof(LandmarkBlock, count) == 1024 && offsetof(LandmarkBlock, params) == 1040 &&
              sizeof(LandmarkBlock) == 1056);

/** LensBlock: the generalization lenses, highest priority first. */
struct alignas(16) LensBlock {
    float shape[LOAMAP_MAX_LENSES][4]; // offset 0:   kind (0 circle, 1 field), LOA, soft, radius
    float place[LOAMAP_MAX_LENSES][4]; // offset 128: translation x, y, field slot, 0
    float rect[LOAMAP_MAX_LENSES][4];  // offset 256: field rectangle x0, y0, x1, y1
    std::int32_t count[4];             // offset 384: lenses, 1 when cut per fragment
};
static_assert(offsetof(LensBlock, place) == 128 && offsetof(LensBlock, rect) == 256 &&
              offsetof(LensBlock, count) == 384 && sizeof(LensBlock) == 400);

/** Name and binding point of each block, for binding and for the offset test. */
struct BlockInfo {
    const char *name;
    GLuint binding;
    std::size_t size;
};
inline constexpr BlockInfo kBlocks[] = {
    {"FrameBlock", kUboFrame, sizeof(FrameBlock)},
    {"LoaBlock", kUboLoa, sizeof(LoaBlock)},
    {"BendBlock", kUboBend, sizeof(BendBlock)},
    {"LandmarkBlock", kUboLandmarks, sizeof(LandmarkBlock)},
    {"LensBlock", kUboLens, sizeof(LensBlock)},
};

} // namespace loamap::gl
