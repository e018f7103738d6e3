// The ground's fragment stage (ground.frag beyond the extent, ground_inside*.frag over it):
// the map's paper, shaded by the sun's shadows (unless WITHOUT_DEPTH_CUES), fogged. Beyond the extent
// (BEYOND_EXTENT) the land or water at the edge goes on, fading into the horizon; whether the
// edge nearest is water comes per vertex. A software rasterizer runs every branch, so both are
// built in variants without what a frame does not use (MapPrograms). Include-only chunk.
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
in float v_water; // water (1) or land (0) at the edge point nearest (GroundPass, per vertex)
#endif

void main() {
    // Unlit: the ground is the map's paper; what stands on it is shaded.
#ifndef WITHOUT_DEPTH_CUES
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
    if (d > 0.0) c = mix(c, loamapLight(vec3(0.0, 0.0, 1.0), u_water.rgb), v_water);
    // Into the clear colour, or in the bent views the fog (their sky's horizon).
    vec3 away = u_fog.a > 0.0 ? u_fog.rgb : u_horizon.rgb;
    c = mix(c, away, smoothstep(0.0, u_fadeM, d));
#endif
    o_color = vec4(loamapFog(c, v_positionEnu), 1.0);
}
