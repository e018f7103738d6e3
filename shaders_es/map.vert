#version 300 es
#include "interface.h"
// Pack tiles: the vertex stage is the deformation chain LOA transition -> landmark
// enhancement -> non-linear projection, each in its own chunk with its own uniforms. The plain
// colour program is built in variants without the parts a frame does not use (WITHOUT_*,
// render/MapPrograms.h): a software vertex stage runs both sides of every branch.
precision highp float;
precision highp int;
#include "chunks/frame_block.glsl"
#include "chunks/lighting.glsl"

layout(location = LOAMAP_ATTR_POSITION) in vec3 a_position;
layout(location = LOAMAP_ATTR_NORMAL) in vec3 a_normal;
layout(location = LOAMAP_ATTR_FEATURE) in uint a_featureId;

uniform vec4 u_kindColor[LOAMAP_KIND_COUNT];       // MapStyle: by feature kind
uniform vec4 u_roadColor[LOAMAP_ROAD_CLASS_COUNT]; // MapStyle: by road style class
uniform float u_outlineShade;                      // MapStyle: casing = road colour * this
uniform int u_colourByHeight; // 1: buildings and blocks shade from u_heightLow to u_heightHigh
uniform vec3 u_heightLow;
uniform vec3 u_heightHigh;
uniform float u_heightTopM;   // height that gets u_heightHigh
uniform mediump int u_blendPass; // LOAMAP_PASS_*: the other pass's features are culled here
uniform int u_kindMask;          // bit k: features of kind k are drawn (stepped terrain: the
                                 // draped kinds go into the drape texture, the rest stand)
uniform mediump int u_blockFloor; // 1: only blocks a zone may clip, flattened onto the ground
uniform vec4 u_blockFloorColor;  // ... in this colour

#include "chunks/feature.glsl"
#include "chunks/loa_transition.glsl"
#include "chunks/feature_state.glsl"
#include "chunks/landmark_enhancement.glsl"
#include "chunks/projection.glsl"

#ifdef LIGHT_PER_VERTEX
out vec4 v_color; // lit
#else
out vec3 v_normalEnu;
flat out vec4 v_color;
#endif
out vec3 v_positionEnu;
flat out uint v_featureId;
flat out int v_kind;
flat out float v_clipCandidate;
out float v_aboveGroundM; // contact shade (chunks/shadow.glsl)
flat out vec3 v_lens; // per fragment lenses: colour alpha, distance alpha, lens membership (-1: none)

void main() {
    Feature f = loadFeature(a_featureId);
    LoaState s = loadFeatureState(a_featureId);
    s.positionEnu = loaPosition(a_position, f, s, u_loaReference.xyz);
    v_featureId = a_featureId;
    vec3 normalEnu = a_normal;
    vec4 colour = u_kindColor[clamp(f.kind, 0, LOAMAP_KIND_COUNT - 1)];
    if (f.kind == LOAMAP_KIND_ROAD) {
        // Style class LOAMAP_ROAD_OUTLINE_STYLE + c is the darker outline (casing) of class c.
        bool outline = f.styleClass >= LOAMAP_ROAD_OUTLINE_STYLE;
        int cls = outline ? f.styleClass - LOAMAP_ROAD_OUTLINE_STYLE : f.styleClass;
        colour = u_roadColor[clamp(cls, 0, LOAMAP_ROAD_CLASS_COUNT - 1)];
        if (outline) colour.rgb *= u_outlineShade;
    }
#ifndef WITHOUT_HEIGHT_COLOURS
    if (u_colourByHeight == 1 && (f.kind == LOAMAP_KIND_BUILDING || f.kind == LOAMAP_KIND_BLOCK))
        colour.rgb = mix(u_heightLow, u_heightHigh, clamp(f.heightM / u_heightTopM, 0.0, 1.0));
#endif
    v_color = vec4(colour.rgb, colour.a * s.alpha);
    v_lens = vec3(colour.a, s.alphaDist, float(s.lensMember));
    bool opaque = v_color.a >= 0.999;
    bool passDecided = s.lensMember < 0; // else each fragment finds its pass
    if (s.alpha <= 0.0 || (u_kindMask & (1 << clamp(f.kind, 0, 30))) == 0 ||
        passDecided && u_blendPass == LOAMAP_PASS_OPAQUE && !opaque ||
        passDecided && u_blendPass == LOAMAP_PASS_TRANSLUCENT && opaque) {
        gl_Position = vec4(2.0, 2.0, 2.0, 1.0); // outside the clip volume: culled
        return;
    }
    v_kind = f.kind;
    vec3 enhanced = landmarkEnhance(s.positionEnu, f, a_featureId, v_clipCandidate);
#ifndef WITHOUT_BLOCK_FLOOR
    if (u_blockFloor == 1) {
        if (f.kind != LOAMAP_KIND_BLOCK || v_clipCandidate < 0.5) {
            gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
            return;
        }
        enhanced.z = f.groundM + 0.05; // walls fold to nothing, the roof to the footprint
        normalEnu = vec3(0.0, 0.0, 1.0);
        v_color = vec4(u_blockFloorColor.rgb, 1.0);
    }
#endif
    v_positionEnu = enhanced;
    v_aboveGroundM = enhanced.z - f.groundM;
    vec3 p = nonLinearProject(enhanced, normalEnu);
#ifdef LIGHT_PER_VERTEX
    v_color.rgb = loamapLight(normalEnu, v_color.rgb);
#else
    v_normalEnu = normalEnu;
#endif
    gl_Position = u_viewProj * vec4(p, 1.0);
}
