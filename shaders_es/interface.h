/* SPDX-License-Identifier: MIT */
/* The vocabulary shared by C++ and GLSL, written in their common subset (#define only), so it
 * is spelled once. C++ includes it through runtime/src/gl/Interface.h; its C++ twins (the pack
 * format's FeatureKind, the public option enums, the uniform-block mirrors) are compared with
 * every constant here by tests/unit/ShaderInterfaceTest.cpp. */
#ifndef LOAMAP_SHADER_INTERFACE_H
#define LOAMAP_SHADER_INTERFACE_H

/* Vertex attribute locations. */
#define LOAMAP_ATTR_POSITION 0
#define LOAMAP_ATTR_NORMAL 1
#define LOAMAP_ATTR_COLOR 2
#define LOAMAP_ATTR_FEATURE 3
#define LOAMAP_ATTR_QUANTIZED 4
#define LOAMAP_ATTR_STEP_NORMAL 5

/* Uniform-block binding points (mirrors: runtime/src/gl/UniformBlocks.h). */
#define LOAMAP_UBO_FRAME 0
#define LOAMAP_UBO_LANDMARKS 1
#define LOAMAP_UBO_LOA 2
#define LOAMAP_UBO_BEND 3
#define LOAMAP_UBO_LENS 4

/* Texture units. */
#define LOAMAP_TEX_FEATURES 0
#define LOAMAP_TEX_DEFORM 1
#define LOAMAP_TEX_LENS 2
#define LOAMAP_TEX_DRAPE 3
#define LOAMAP_TEX_LENS_FIELDS 4
#define LOAMAP_TEX_FEATURE_STATE 5
#define LOAMAP_TEX_SHADOW 6 /* the sun's depth map (render/ShadowMap.h), always a depth texture */

/* Limits. */
#define LOAMAP_MAX_LOAS 16      /* pack::kMaxLoas */
#define LOAMAP_MAX_LANDMARKS 64 /* landmarks enhanced at once (MaxLM upper bound) */
/* A block's clip candidacy in its deformation texel (w): 0 none, 1 + k the one zone k that may
   clip it, LOAMAP_ANY_ZONE several (chunks/landmark_block.glsl). */
#define LOAMAP_ANY_ZONE 65            /* LOAMAP_MAX_LANDMARKS + 1 */
#define LOAMAP_FEATURE_TEX_WIDTH 2048 /* 1 << LOAMAP_FEATURE_TEX_SHIFT */
#define LOAMAP_FEATURE_TEX_SHIFT 11
#define LOAMAP_MAX_LENSES 8          /* loamap::kMaxLenses */
#define LOAMAP_LENS_FIELD_TEXELS 256 /* a lens field's side (lens/LensField.h) */

/* Feature kinds (pack::FeatureKind). */
#define LOAMAP_KIND_BUILDING 0
#define LOAMAP_KIND_BLOCK 1
#define LOAMAP_KIND_LANDMARK 2
#define LOAMAP_KIND_ROAD 3
#define LOAMAP_KIND_WATER 4
#define LOAMAP_KIND_GREEN 5
#define LOAMAP_KIND_WOOD 6
#define LOAMAP_KIND_TERRAIN 7
#define LOAMAP_KIND_GROUND 8
#define LOAMAP_KIND_COUNT 9

/* Road style classes: 0..LOAMAP_ROAD_CLASS_COUNT-1; LOAMAP_ROAD_OUTLINE_STYLE + c is the
 * outline (casing) of class c (pack::kRoadOutlineStyle). */
#define LOAMAP_ROAD_CLASS_COUNT 9
#define LOAMAP_ROAD_OUTLINE_STYLE 16

/* Feature texture packing: kind + LOAMAP_PACK_LOA * loa + LOAMAP_PACK_LAST_LOA * last LOA. */
#define LOAMAP_PACK_LOA 16
/* City pass of a draw (u_blendPass): everything (the id pass), the opaque features only, the
 * translucent ones only. A feature's alpha is one value (from its centre), so the vertex
 * shader culls a whole feature that belongs to the other pass before any fragment runs. */
#define LOAMAP_PASS_ALL 0
#define LOAMAP_PASS_OPAQUE 1
#define LOAMAP_PASS_TRANSLUCENT 2
/* Feature flags (texel 3*id+1, w; pack::kFeatureFlag*): a finer / coarser version of the same
 * road or area is stored for the neighbouring LOAs: this one cuts in / out where the dominant
 * LOA changes instead of fading (simplified to a pixel, the swap is not visible). */
#define LOAMAP_FEATURE_FLAG_FINER 2
#define LOAMAP_FEATURE_FLAG_COARSER 4
#define LOAMAP_PACK_LAST_LOA 256

/* LOA transitions (loamap::TransitionMode; the C API spells them LOAMAP_TRANSITION_*). */
#define LOAMAP_LOA_TRANSITION_ALPHA 0
#define LOAMAP_LOA_TRANSITION_VERTICAL 1

/* Terrain styles (loamap::TerrainStyle) and gamma modes (loamap::GammaMode). */
#define LOAMAP_TERRAIN_SHADED 0
#define LOAMAP_TERRAIN_HYPSOMETRIC 1
#define LOAMAP_TERRAIN_TINTED 2
#define LOAMAP_TERRAIN_TANAKA 3
#define LOAMAP_GAMMA_GLOBAL 0
#define LOAMAP_GAMMA_DISTANCE 1
#define LOAMAP_GAMMA_LENS 2
#define LOAMAP_TERRAIN_RAMP_SIZE 6

/* Id buffer: RGB = 24-bit feature id (R high byte), 0 = nothing. */
#define LOAMAP_ID_BITS 24

#endif
