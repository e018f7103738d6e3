#version 300 es
precision highp float;
#include "interface.h"
#include "chunks/frame_block.glsl"

uniform float u_horizonSin; // sin of the horizon's elevation: sigma * alpha of the bend
uniform vec4 u_skyHorizon;
uniform vec4 u_skyZenith;
uniform vec4 u_clear;       // below the horizon: the map's background
in vec4 v_farPoint;
out vec4 o_color;

void main() {
    vec3 ray = normalize(v_farPoint.xyz / v_farPoint.w - u_eyeEnu);
    float above = ray.z - u_horizonSin;
    o_color = above < 0.0 ? u_clear : mix(u_skyHorizon, u_skyZenith, smoothstep(0.0, 0.4, above));
}
