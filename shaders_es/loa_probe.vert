#version 300 es
#include "interface.h"
// Test probe: spanContribution(first, last, d) for points (d, first, last), returned by
// transform feedback, so tests compare the GLSL LOA chunk with loa::spanContribution
// (LoaSelection.cpp); first == last is loaContribution(u_loaRange[first], d).
precision highp float;
precision highp int;
layout(location = LOAMAP_ATTR_POSITION) in vec3 a_position; // distance (m), first, last LOA
#include "chunks/feature.glsl"
#include "chunks/loa_transition.glsl"
out float v_contribution;
void main() {
    v_contribution = spanContribution(int(a_position.y), int(a_position.z), a_position.x);
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
