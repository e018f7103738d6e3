// SPDX-License-Identifier: MIT
// C++ view of shaders_es/interface.h: the attribute locations and block binding points come
// from that one file (written in the C/GLSL common subset), so they cannot drift.
#pragma once

#include "Gl.h"

#include <interface.h>

// The shaders find a feature's texel row by a shift (chunks/feature.glsl: featureTexelAt).
static_assert(LOAMAP_FEATURE_TEX_WIDTH == 1 << LOAMAP_FEATURE_TEX_SHIFT);
static_assert(LOAMAP_ANY_ZONE == LOAMAP_MAX_LANDMARKS + 1);

namespace loamap::gl {

enum : GLuint {
    kAttrPosition = LOAMAP_ATTR_POSITION,
    kAttrNormal = LOAMAP_ATTR_NORMAL,
    kAttrColor = LOAMAP_ATTR_COLOR,
    kAttrFeature = LOAMAP_ATTR_FEATURE,
    kAttrQuantized = LOAMAP_ATTR_QUANTIZED,
    kAttrStepNormal = LOAMAP_ATTR_STEP_NORMAL,
};

enum : GLuint {
    kUboFrame = LOAMAP_UBO_FRAME,
    kUboLandmarks = LOAMAP_UBO_LANDMARKS,
    kUboLoa = LOAMAP_UBO_LOA,
    kUboBend = LOAMAP_UBO_BEND,
    kUboLens = LOAMAP_UBO_LENS,
};

} // namespace loamap::gl
