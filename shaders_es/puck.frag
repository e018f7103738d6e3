#version 300 es
// The user's position: u_shape 0 an arrow pointing along the heading (a chevron with a white
// rim), 1 a dot (heading unknown), 2 the accuracy circle (a translucent disc with a rim).
// u_alpha is 1 where it is in front and PuckOptions::hiddenAlpha behind buildings.
precision mediump float;
#include "interface.h"

uniform vec4 u_colour;
uniform float u_alpha;
uniform int u_shape;

in highp vec2 v_local;
in highp vec3 v_positionEnu;
out vec4 o_color;

// Signed distance to the arrow: a triangle (tip at y = 0.9) notched at its base.
float arrow(vec2 p) {
    vec2 q = vec2(abs(p.x), p.y);
    float outer = max(dot(q - vec2(0.0, 0.9), normalize(vec2(1.8, 0.7))), -0.75 - q.y);
    float notch = dot(q - vec2(0.0, -0.35), normalize(vec2(1.8, 0.9)));
    return max(outer, -notch);
}

void main() {
    float d;
    if (u_shape == 2) {
        d = length(v_local) - 1.0;
        float rim = smoothstep(0.04, 0.0, abs(d));
        float inside = step(d, 0.0);
        float a = max(0.18 * inside, 0.6 * rim);
        if (a <= 0.0) discard;
        o_color = vec4(u_colour.rgb, a * u_alpha);
        return;
    }
    d = u_shape == 0 ? arrow(v_local) : length(v_local) - 0.6;
    float w = fwidth(d);
    float body = smoothstep(w, -w, d);
    float rim = smoothstep(w, -w, d - 0.18);
    if (rim <= 0.0) discard;
    vec3 c = mix(vec3(1.0), u_colour.rgb, body);
    o_color = vec4(c, rim * u_alpha);
}
