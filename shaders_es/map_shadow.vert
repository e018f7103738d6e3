#version 300 es
#include "interface.h"
// The sun's depth map (render/ShadowMap.h): the city's casters where the colour pass draws
// them (map.vert's chain: LOA state, vertical growth, landmark enhancement; no bend, no
// colour), culled where the id pass would not show them (under half their contribution).
precision highp float;
precision highp int;
#include "chunks/frame_block.glsl"

layout(location = LOAMAP_ATTR_POSITION) in vec3 a_position;
layout(location = LOAMAP_ATTR_FEATURE) in uint a_featureId;

uniform int u_kindMask;   // bit k: features of kind k cast
uniform int u_checkKinds; // 1: a whole tile (its kinds unknown); 0: the CPU chose the casters

#include "chunks/feature.glsl"
#include "chunks/loa_transition.glsl"
#include "chunks/feature_state.glsl"
#include "chunks/landmark_enhancement.glsl"

out vec3 v_positionEnu;
flat out vec4 v_color;
flat out int v_kind;
flat out float v_clipCandidate;
flat out vec3 v_lens; // as map.vert's: colour alpha 1, distance alpha, lens membership

void main() {
    LoaState s = loadFeatureState(a_featureId);
    if (s.alpha < 0.5 && s.lensMember < 0) {
        gl_Position = vec4(2.0, 2.0, 2.0, 1.0); // outside the clip volume: culled
        return;
    }
    vec4 d = texelFetch(u_deform, featureTexelAt(int(a_featureId)), 0);
    v_clipCandidate = d.w;
    v_color = vec4(1.0, 1.0, 1.0, s.alpha);
    v_lens = vec3(1.0, s.alphaDist, float(s.lensMember));
    vec3 p = a_position;
    // Most casters stand as stored: no landmark's zone moves or clips them, no lens weighs
    // them, they do not grow (the vertical transition) and the CPU chose them by kind. Only
    // the others read their feature (three texels a vertex: the pass is vertex-bound).
    bool moved = d.z != 1.0 || d.x != 0.0 || d.y != 0.0;
    if (moved || d.w > 0.5 || s.lensMember >= 0 || u_transition == LOAMAP_LOA_TRANSITION_VERTICAL ||
        u_checkKinds == 1) {
        Feature f = loadFeature(a_featureId);
        if ((u_kindMask & (1 << clamp(f.kind, 0, 30))) == 0) {
            gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
            return;
        }
        v_kind = f.kind;
        p = loaPosition(p, f, s, u_loaReference.xyz);
        if (moved)
            p = vec3(f.centreEnu + d.xy + (p.xy - f.centreEnu) * d.z,
                     f.groundM + (p.z - f.groundM) * d.z);
    } else {
        v_kind = LOAMAP_KIND_BUILDING; // not a zone's clip candidate: the kind is not read
    }
    v_positionEnu = p;
    gl_Position = u_viewProj * vec4(p, 1.0);
}
