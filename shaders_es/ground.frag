#version 300 es
precision mediump float;
#include "interface.h"
#include "chunks/frame_block.glsl"

uniform vec4 u_colour; // MapStyle: the ground kind's colour

in highp vec3 v_positionEnu;
out vec4 o_color;

void main() {
    // Unlit: the ground is the map's paper; what stands on it is shaded.
    o_color = vec4(loamapFog(u_colour.rgb, v_positionEnu), 1.0);
}
