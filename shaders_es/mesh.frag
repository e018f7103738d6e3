#version 300 es
precision mediump float;
#include "chunks/lighting.glsl"

in vec3 v_normalEnu;
in vec4 v_color;
out vec4 o_color;

void main() {
    o_color = vec4(loamapLight(v_normalEnu, v_color.rgb), v_color.a);
}
