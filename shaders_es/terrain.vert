#version 300 es
#include "interface.h"
// Terrain (thesis ch. 5): smooth tiles, or the stepped mesh from the CPU tessellation with
// both heights per vertex: height = (1 - γ) z + γ z_q, normals likewise, no re-tessellation.
precision highp float;
precision highp int;
#include "chunks/frame_block.glsl"

layout(location = LOAMAP_ATTR_POSITION) in vec3 a_position;   // z = smooth height
layout(location = LOAMAP_ATTR_NORMAL) in vec3 a_normal;       // smooth normal
layout(location = LOAMAP_ATTR_FEATURE) in uint a_featureId;
layout(location = LOAMAP_ATTR_QUANTIZED) in float a_quantized; // stepped height (stepped mesh)
layout(location = LOAMAP_ATTR_STEP_NORMAL) in vec3 a_stepNormal;

uniform int u_stepped;       // 1: the stepped mesh is bound
uniform int u_gammaMode;     // LOAMAP_GAMMA_*
uniform float u_gamma;
uniform vec2 u_gammaRangeM;  // distance mode: smooth at x, stepped from y
uniform highp sampler2D u_lens;
uniform vec4 u_lensBoundsM;  // x0, y0, x1, y1 of the lens texture on the ground

#include "chunks/projection.glsl"

out vec3 v_normalEnu;
out vec2 v_groundXY; // unbent plan position: where the drape texture is sampled
out float v_heightM;
out float v_shownM; // the height drawn (the sun's depth map is looked up there)
out float v_levelM;
flat out float v_flatLevelM; // tread level, or a wall's top (provoking = last vertex)
flat out uint v_featureId;
out float v_wall;

float terrainGamma(vec3 p) {
    if (u_stepped == 0) return 0.0;
    if (u_gammaMode == LOAMAP_GAMMA_DISTANCE) return clamp((distance(u_eyeEnu, p) - u_gammaRangeM.x) / max(u_gammaRangeM.y - u_gammaRangeM.x, 1.0), 0.0, 1.0);
    if (u_gammaMode == LOAMAP_GAMMA_LENS) {
        vec2 uv = (p.xy - u_lensBoundsM.xy) / (u_lensBoundsM.zw - u_lensBoundsM.xy);
        return textureLod(u_lens, uv, 0.0).r;
    }
    return clamp(u_gamma, 0.0, 1.0);
}

void main() {
    float gamma = terrainGamma(a_position);
    float zq = u_stepped == 1 ? a_quantized : a_position.z;
    vec3 p = vec3(a_position.xy, mix(a_position.z, zq, gamma));
    vec3 n = u_stepped == 1 ? normalize(mix(a_normal, a_stepNormal, gamma)) : a_normal;
    v_heightM = a_position.z;
    v_shownM = p.z;
    v_levelM = zq;
    v_flatLevelM = zq;
    v_wall = u_stepped == 1 ? 1.0 - step(0.5, a_stepNormal.z) : 0.0;
    v_featureId = a_featureId;
    v_groundXY = a_position.xy;
    vec3 bent = nonLinearProject(p, n);
    v_normalEnu = n;
    gl_Position = u_viewProj * vec4(bent, 1.0);
}
