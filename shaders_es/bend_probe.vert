#version 300 es
#include "interface.h"
// Test probe: runs the projection chunk on points and returns them by transform feedback, so
// tests compare the GLSL bend with the C++ one (NonLinearView.cpp).
precision highp float;
layout(location = LOAMAP_ATTR_POSITION) in vec3 a_position;
layout(location = LOAMAP_ATTR_NORMAL) in vec3 a_normal;
#include "chunks/projection.glsl"
out vec3 v_bent;
out vec3 v_bentNormal;
void main() {
    vec3 n = a_normal;
    v_bent = nonLinearProject(a_position, n);
    v_bentNormal = n;
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
