// The ground's fragment stage (ground.frag beyond the extent, ground_inside*.frag over it):
// the map's paper, shaded by the sun's shadows (unless WITHOUT_DEPTH_CUES), fogged. Beyond the extent
// (BEYOND_EXTENT) the land or water at the edge goes on, fading into the horizon. A software
// rasterizer runs every branch, so the grid over the extent, most of the screen, skips the
// edge's code. Include-only chunk.
#include "interface.h"
#include "chunks/frame_block.glsl"
#include "chunks/lighting.glsl"
#include "chunks/shadow.glsl"

uniform vec4 u_colour;        // MapStyle: the ground kind's colour
in highp vec3 v_positionEnu;
out vec4 o_color;

#ifdef BEYOND_EXTENT
uniform vec4 u_water;         // MapStyle: the water kind's colour
uniform vec4 u_horizon;       // what the land beyond the extent fades into: the clear colour
uniform highp vec4 u_extent;  // the pack's box x0, y0, x1, y1 (ENU m)
uniform highp float u_fadeM;  // how far beyond the box the land fades out
// The pack's EDGE: 128 samples counter-clockwise around the box from (x0, y0), a quarter per
// side, four to a vec4; 1 where water lies at the edge.
uniform vec4 u_edge[32];

float edgeSample(int k) {
    k = (k + 128) % 128;
    return u_edge[k / 4][k % 4];
}

// Water (1) or land (0) at the edge point nearest p, which lies outside the box.
float edgeWater(highp vec2 p) {
    highp vec2 q = clamp(p, u_extent.xy, u_extent.zw);
    highp vec2 size = max(u_extent.zw - u_extent.xy, vec2(1e-3));
    highp vec4 out4 = vec4(u_extent.y - p.y, p.x - u_extent.z, p.y - u_extent.w,
                           u_extent.x - p.x); // beyond the bottom, right, top, left side
    highp float t;
    highp float m = max(max(out4.x, out4.y), max(out4.z, out4.w));
    if (m == out4.x)
        t = (q.x - u_extent.x) / size.x;
    else if (m == out4.y)
        t = 1.0 + (q.y - u_extent.y) / size.y;
    else if (m == out4.z)
        t = 2.0 + (u_extent.z - q.x) / size.x;
    else
        t = 3.0 + (u_extent.w - q.y) / size.y;
    highp float i = t * 32.0 - 0.5; // sample k's centre at t = (k + 0.5) / 32
    highp float k0 = floor(i);
    return mix(edgeSample(int(k0)), edgeSample(int(k0) + 1), i - k0);
}
#endif

void main() {
    // Unlit: the ground is the map's paper; what stands on it is shaded.
#if defined(BEYOND_EXTENT) || !defined(WITHOUT_DEPTH_CUES)
    vec3 c = loamapPaperShadow(u_colour.rgb, loamapSunlight(v_positionEnu, vec3(0.0, 0.0, 1.0)));
#else
    vec3 c = loamapPaperShadow(u_colour.rgb, 1.0);
#endif
#ifdef BEYOND_EXTENT
    // Beyond the extent there is no data: the land or water at the edge goes on, fading into
    // the horizon, so the world has no edge.
    highp vec2 p = v_positionEnu.xy;
    highp vec2 outside = max(max(u_extent.xy - p, p - u_extent.zw), vec2(0.0));
    highp float d = length(outside);
    // Water lit as the pack's water is (flat, facing up); the land is paper, unlit.
    if (d > 0.0) c = mix(c, loamapLight(vec3(0.0, 0.0, 1.0), u_water.rgb), edgeWater(p));
    // Into the clear colour, or in the bent views the fog (their sky's horizon).
    vec3 away = u_fog.a > 0.0 ? u_fog.rgb : u_horizon.rgb;
    c = mix(c, away, smoothstep(0.0, u_fadeM, d));
#endif
    o_color = vec4(loamapFog(c, v_positionEnu), 1.0);
}
