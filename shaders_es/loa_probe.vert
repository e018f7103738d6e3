#version 300 es
#include "interface.h"
// Test probe: loaContribution(u_loaRange[k], d) for points (d, k), returned by transform
// feedback, so tests compare the GLSL LOA chunk with loa::contribution (LoaSelection.cpp).
precision highp float;
precision highp int;
layout(location = LOAMAP_ATTR_POSITION) in vec3 a_position; // x = distance (m), y = LOA index
#include "chunks/feature.glsl"
#include "chunks/loa_transition.glsl"
out float v_contribution;
void main() {
    v_contribution = loaContribution(u_loaRange[int(a_position.y)], a_position.x);
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
