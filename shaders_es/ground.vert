#version 300 es
#include "interface.h"
// The ground under the city: a flat grid over the pack's extent, bent with the
// scene, drawn first without depth so that everything else lies on it.
precision highp float;
precision highp int;
#include "chunks/frame_block.glsl"

layout(location = LOAMAP_ATTR_POSITION) in vec3 a_position;
layout(location = LOAMAP_ATTR_COLOR) in float a_water; // beyond: water at the edge nearest

#include "chunks/projection.glsl"

out vec3 v_positionEnu;
out float v_water;

void main() {
    vec3 n = vec3(0.0, 0.0, 1.0);
    v_positionEnu = a_position;
    v_water = a_water;
    vec3 bent = nonLinearProject(a_position, n);
    gl_Position = u_viewProj * vec4(bent, 1.0);
}
