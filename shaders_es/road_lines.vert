#version 300 es
#include "interface.h"
// Roads at their minimum width on screen (MapStyle::roadMinWidthPx): the network's centrelines
// as a ribbon (chunks/ribbon.glsl) u_widthPx wide, under the road's own surface where that is
// wider (and faded out where that is twice the minimum), faded as the LOAs that draw the road fade (chunks/loa_transition.glsl), bent with the
// scene. Lifted a little more with distance, where the depth buffer resolves less.
precision highp float;
precision highp int;
#include "chunks/frame_block.glsl"

layout(location = LOAMAP_ATTR_POSITION) in vec3 a_position; // the node (ENU m, on the ground)
layout(location = LOAMAP_ATTR_NORMAL) in vec3 a_previous;   // the node before (itself at the start)
layout(location = LOAMAP_ATTR_COLOR) in vec3 a_next;        // the node after (itself at the end)
layout(location = LOAMAP_ATTR_STEP_NORMAL) in float a_side; // -1 left, +1 right
layout(location = LOAMAP_ATTR_FEATURE) in float a_road;     // class + 16 first LOA + 256 last LOA

uniform float u_widthPx;
uniform float u_liftM;                             // at the eye; grows by u_liftPerM per metre
uniform float u_liftPerM;
uniform vec4 u_roadColor[LOAMAP_ROAD_CLASS_COUNT]; // MapStyle: by road style class
uniform float u_roadWidthM[LOAMAP_ROAD_CLASS_COUNT]; // a road's usual width with its casing

#include "chunks/feature.glsl"
#include "chunks/loa_transition.glsl"
#include "chunks/ribbon.glsl"
#include "chunks/projection.glsl"

out vec3 v_positionEnu;
out vec3 v_normalEnu;
flat out vec4 v_colour;

void main() {
    int code = int(a_road + 0.5);
    int cls = code % 16, first = (code / 16) % 16, last = code / 256;
    float d = distance(a_position, u_loaReference.xyz);
    int dom = dominantLoa(d);
    float shown = dom >= first && dom <= last ? 1.0 : 0.0;
    float alpha = mix(spanContribution(first, last, d), shown, max(u_snap, bentSnap(a_position.xy)));
    // Only where the road's own surface is narrower than twice the minimum: wider, it covers
    // the ribbon while opaque and would show it through while it fades out.
    float ownPx = u_roadWidthM[clamp(cls, 0, LOAMAP_ROAD_CLASS_COUNT - 1)] /
                  (u_metresPerPxAt1M * max(distance(u_eyeEnu, a_position), 1e-3));
    alpha *= 1.0 - smoothstep(u_widthPx, 2.0 * u_widthPx, ownPx);
    vec4 colour = u_roadColor[clamp(cls, 0, LOAMAP_ROAD_CLASS_COUNT - 1)];
    v_colour = vec4(colour.rgb, colour.a * alpha);
    if (alpha <= 0.0) {
        gl_Position = vec4(2.0, 2.0, 2.0, 1.0); // outside the clip volume: culled
        return;
    }
    vec3 p = ribbonVertex(a_position, a_previous, a_next, a_side, u_widthPx, 0.0);
    p.z += u_liftM + u_liftPerM * distance(u_eyeEnu, a_position);
    v_positionEnu = p;
    vec3 up = vec3(0.0, 0.0, 1.0);
    gl_Position = u_viewProj * vec4(nonLinearProject(p, up), 1.0);
    v_normalEnu = up;
}
