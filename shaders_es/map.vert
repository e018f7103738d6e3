#version 300 es
#include "interface.h"
// Pack tiles: the vertex stage is the deformation chain LOA transition -> landmark
// enhancement -> non-linear projection, each in its own chunk with its own uniforms.
precision highp float;
precision highp int;

layout(location = LOAMAP_ATTR_POSITION) in vec3 a_position;
layout(location = LOAMAP_ATTR_NORMAL) in vec3 a_normal;
layout(location = LOAMAP_ATTR_FEATURE) in uint a_featureId;

uniform mat4 u_viewProj;
uniform vec3 u_eyeEnu;
uniform vec4 u_kindColor[9];  // by feature kind
uniform vec4 u_roadColor[9];  // by road style class
uniform int u_colourByHeight; // 1: buildings and blocks shade from light (low) to dark (80 m+)

#include "chunks/feature.glsl"
#include "chunks/loa_transition.glsl"
#include "chunks/landmark_enhancement.glsl"
#include "chunks/projection.glsl"

out vec3 v_normalEnu;
out vec3 v_positionEnu;
flat out vec4 v_color;
flat out uint v_featureId;
flat out int v_kind;
flat out float v_clipCandidate;

void main() {
    Feature f = loadFeature(a_featureId);
    LoaState s = loaTransition(a_position, f, u_eyeEnu);
    v_featureId = a_featureId;
    vec3 normalEnu = a_normal;
    vec4 colour = u_kindColor[clamp(f.kind, 0, 8)];
    if (f.kind == 3) {
        // Style class 16 + c is the darker outline (casing) of road class c.
        bool outline = f.styleClass >= 16;
        colour = u_roadColor[clamp(outline ? f.styleClass - 16 : f.styleClass, 0, 8)];
        if (outline) colour.rgb *= 0.62;
    }
    if (u_colourByHeight == 1 && (f.kind == 0 || f.kind == 1))
        colour.rgb = mix(vec3(0.93, 0.89, 0.80), vec3(0.55, 0.45, 0.40), clamp(f.heightM / 80.0, 0.0, 1.0));
    v_color = vec4(colour.rgb, colour.a * s.alpha);
    if (s.alpha <= 0.0) {
        gl_Position = vec4(2.0, 2.0, 2.0, 1.0); // outside the clip volume: culled
        return;
    }
    v_kind = f.kind;
    vec3 enhanced = landmarkEnhance(s.positionEnu, f, a_featureId, v_clipCandidate);
    v_positionEnu = enhanced;
    vec3 p = nonLinearProject(enhanced, normalEnu);
    v_normalEnu = normalEnu;
    gl_Position = u_viewProj * vec4(p, 1.0);
}
