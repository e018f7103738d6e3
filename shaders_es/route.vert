#version 300 es
#include "interface.h"
// The route overlay: a ribbon along the route (chunks/ribbon.glsl), on the ground it follows,
// as wide as u_widthPx on screen where the camera is (never narrower than u_minWidthM), bent
// with the scene.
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
uniform float u_liftM; // above the ground the points lie on

#include "chunks/ribbon.glsl"
#include "chunks/projection.glsl"

out vec3 v_positionEnu;
out float v_along;

void main() {
    vec3 p = ribbonVertex(a_position, a_previous, a_next, a_side, u_widthPx, u_minWidthM) +
             vec3(0.0, 0.0, u_liftM);
    v_positionEnu = p;
    v_along = a_along;
    vec3 up = vec3(0.0, 0.0, 1.0);
    gl_Position = u_viewProj * vec4(nonLinearProject(p, up), 1.0);
}
