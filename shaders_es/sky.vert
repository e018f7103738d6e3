#version 300 es
#include "interface.h"
// The sky of the bent views: one full-screen triangle behind everything. Each
// corner carries its homogeneous world point on the far plane, which is linear in screen
// space, so every fragment gets its exact view ray.
precision highp float;
#include "chunks/frame_block.glsl"

uniform mat4 u_invViewProj;
out vec4 v_farPoint;

void main() {
    vec2 ndc = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
    v_farPoint = u_invViewProj * vec4(ndc, 1.0, 1.0);
    gl_Position = vec4(ndc, 0.0, 1.0);
}
