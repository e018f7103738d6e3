#version 300 es
// The route overlay: one colour, fogged like the city; u_alpha is 1 where the route is in
// front and RouteOverlayOptions::hiddenAlpha where a building or block stands before it.
precision mediump float;
#include "interface.h"
#include "chunks/frame_block.glsl"

uniform vec4 u_colour;
uniform float u_alpha;

in highp vec3 v_positionEnu;
out vec4 o_color;

void main() {
    o_color = vec4(loamapFog(u_colour.rgb, v_positionEnu), u_colour.a * u_alpha);
}
