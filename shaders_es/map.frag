#version 300 es
precision mediump float;
#include "interface.h"
#include "chunks/lighting.glsl"
#include "chunks/landmark_block.glsl"

uniform mediump int u_blendPass; // LOAMAP_PASS_*

in vec3 v_normalEnu;
in highp vec3 v_positionEnu;
flat in vec4 v_color;
flat in highp uint v_featureId;
flat in int v_kind;
flat in float v_clipCandidate;
out vec4 o_color;

void main() {
    bool opaque = v_color.a >= 0.999;
    if (u_blendPass == LOAMAP_PASS_OPAQUE && !opaque ||
        u_blendPass == LOAMAP_PASS_TRANSLUCENT && opaque)
        discard;
    if (v_kind == LOAMAP_KIND_BLOCK && v_clipCandidate > 0.5 && landmarkClips(v_positionEnu.xy)) discard;
    o_color = vec4(loamapFog(loamapLight(v_normalEnu, v_color.rgb), v_positionEnu), v_color.a);
}
