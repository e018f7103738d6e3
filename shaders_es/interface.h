/* SPDX-License-Identifier: MIT */
/* Shared by C++ and GLSL (written in their common subset: #define only).
 * Attribute locations and uniform-block binding points. tests/unit/ShaderInterfaceTest.cpp
 * checks these against the C++ enums in runtime/src/gl/Interface.h. */
#ifndef LOAMAP_SHADER_INTERFACE_H
#define LOAMAP_SHADER_INTERFACE_H

#define LOAMAP_ATTR_POSITION 0
#define LOAMAP_ATTR_NORMAL 1
#define LOAMAP_ATTR_COLOR 2
#define LOAMAP_ATTR_FEATURE 3
#define LOAMAP_ATTR_QUANTIZED 4
#define LOAMAP_ATTR_STEP_NORMAL 5

#define LOAMAP_UBO_FRAME 0
#define LOAMAP_UBO_LANDMARKS 1

#endif
