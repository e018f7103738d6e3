#version 300 es
#include "interface.h"
// The route overlay: a ribbon along the route, on the ground it follows, as wide as
// u_widthPx on screen where the camera is (never narrower than u_minWidthM), bent with the
// scene. Each route point is two vertices, one on each side; joins are mitred.
precision highp float;
precision highp int;
#include "chunks/frame_block.glsl"

layout(location = LOAMAP_ATTR_POSITION) in vec3 a_position; // the route point (ENU m)
layout(location = LOAMAP_ATTR_NORMAL) in vec3 a_previous;   // the point before (itself at the start)
layout(location = LOAMAP_ATTR_COLOR) in vec3 a_next;        // the point after (itself at the end)
layout(location = LOAMAP_ATTR_STEP_NORMAL) in float a_side; // -1 left, +1 right
layout(location = LOAMAP_ATTR_FEATURE) in float a_along;    // metres along the route

uniform float u_widthPx;
uniform float u_minWidthM;
uniform float u_liftM;           // above the ground the points lie on
uniform float u_metresPerPxAt1M; // 2 tan(fov / 2) / viewport height: a pixel's size 1 m away

#include "chunks/projection.glsl"

out vec3 v_positionEnu;
out float v_along;

vec2 leftNormal(vec2 d) {
    float l = length(d);
    return l > 1e-6 ? vec2(-d.y, d.x) / l : vec2(0.0);
}

void main() {
    vec2 n0 = leftNormal(a_position.xy - a_previous.xy);
    vec2 n1 = leftNormal(a_next.xy - a_position.xy);
    vec2 n = n0 + n1;
    n = length(n) > 1e-6 ? normalize(n) : (length(n1) > 0.0 ? n1 : n0);
    // Mitre: keep the ribbon's width across the join, at most twice it at sharp corners.
    float along = max(dot(n, length(n1) > 0.0 ? n1 : n0), 0.5);
    float widthM = max(u_widthPx * u_metresPerPxAt1M * distance(u_eyeEnu, a_position), u_minWidthM);
    vec3 p = a_position + vec3(-a_side * n * (0.5 * widthM / along), u_liftM);
    v_positionEnu = p;
    v_along = a_along;
    vec3 up = vec3(0.0, 0.0, 1.0);
    gl_Position = u_viewProj * vec4(nonLinearProject(p, up), 1.0);
}
