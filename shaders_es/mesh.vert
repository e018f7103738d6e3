#version 300 es
#include "interface.h"
// Lit, coloured mesh: the foundation's minimal program. Positions are metres relative to the
// mesh origin; u_model places them in the ENU frame (x east, y north, z up).
precision highp float;
#include "chunks/frame_block.glsl"

layout(location = LOAMAP_ATTR_POSITION) in vec3 a_position;
layout(location = LOAMAP_ATTR_NORMAL) in vec3 a_normal;
layout(location = LOAMAP_ATTR_COLOR) in vec4 a_color;

uniform mat4 u_model;

out vec3 v_normalEnu;
out vec4 v_color;

void main() {
    vec4 posEnu = u_model * vec4(a_position, 1.0);
    v_normalEnu = mat3(u_model) * a_normal;
    v_color = a_color;
    gl_Position = u_viewProj * posEnu;
}
