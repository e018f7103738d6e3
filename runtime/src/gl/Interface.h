// SPDX-License-Identifier: MIT
// C++ view of shaders_es/interface.h. ShaderInterfaceTest checks both agree.
#pragma once

#include "Gl.h"

namespace loamap::gl {

enum : GLuint {
    kAttrPosition = 0,
    kAttrNormal = 1,
    kAttrColor = 2,
    kAttrFeature = 3,
    kAttrQuantized = 4,
    kAttrStepNormal = 5,
};

enum : GLuint {
    kUboFrame = 0,
    kUboLandmarks = 1,
};

} // namespace loamap::gl
