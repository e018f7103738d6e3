#version 300 es
// The route overlay: one colour, fogged like the city; u_alpha is 1 where the route is in
// front and RouteOverlayOptions::hiddenAlpha where a building or block stands before it; the
// part already travelled is greyer and fainter.
precision mediump float;
#include "interface.h"
#include "chunks/frame_block.glsl"

uniform vec4 u_colour;
uniform float u_alpha;
uniform highp float u_travelledM; // the part behind the user is dimmed (< 0: none)

in highp vec3 v_positionEnu;
in highp float v_along;
out vec4 o_color;

void main() {
    vec3 c = u_colour.rgb;
    float a = u_colour.a * u_alpha;
    if (v_along < u_travelledM) { // travelled: greyer and fainter
        c = mix(c, vec3(dot(c, vec3(0.3, 0.59, 0.11))), 0.7);
        a *= 0.55;
    }
    o_color = vec4(loamapFog(c, v_positionEnu), a);
}
