#version 300 es
#include "interface.h"
// The user's position (nav/PuckPass): a square on the ground about the position, u_sizePx
// across on screen where it is (or u_radiusM across the ground, for the accuracy circle,
// whichever is larger), turned to the heading and bent with the scene. The fragment stage
// cuts the shape out of it.
precision highp float;
precision highp int;
#include "chunks/frame_block.glsl"

layout(location = LOAMAP_ATTR_POSITION) in vec2 a_corner; // -1..1

uniform vec3 u_centre;           // the position on the ground (ENU m)
uniform float u_headingRad;      // clockwise from north
uniform float u_sizePx;          // the marker's size on screen
uniform float u_radiusM;         // 0, or the accuracy circle's radius on the ground
uniform float u_liftM;           // above the ground
uniform float u_metresPerPxAt1M; // 2 tan(fov / 2) / viewport height

#include "chunks/projection.glsl"

out vec2 v_local; // -1..1 across the square, y along the heading
out vec3 v_positionEnu;

void main() {
    float halfM = 0.5 * u_sizePx * u_metresPerPxAt1M * distance(u_eyeEnu, u_centre);
    halfM = max(halfM, u_radiusM);
    float s = sin(u_headingRad), c = cos(u_headingRad);
    // Local x right of the heading, y along it; ENU x east, y north.
    vec2 along = vec2(s, c), right = vec2(c, -s);
    vec2 offset = (a_corner.x * right + a_corner.y * along) * halfM;
    vec3 p = u_centre + vec3(offset, u_liftM);
    v_local = a_corner;
    v_positionEnu = p;
    vec3 up = vec3(0.0, 0.0, 1.0);
    gl_Position = u_viewProj * vec4(nonLinearProject(p, up), 1.0);
}
