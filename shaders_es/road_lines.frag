#version 300 es
// Roads at their minimum width: the road's colour lit as its flat top is (chunks/lighting.glsl)
// and fogged like the city.
precision mediump float;
#include "interface.h"
#include "chunks/lighting.glsl"

in highp vec3 v_positionEnu;
in vec3 v_normalEnu;
flat in vec4 v_colour;
out vec4 o_color;

void main() {
    if (v_colour.a <= 0.0) discard;
    o_color = vec4(loamapFog(loamapLight(v_normalEnu, v_colour.rgb), v_positionEnu), v_colour.a);
}
