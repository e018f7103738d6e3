// Depth cues (thesis 3.9.3): how much of the sun reaches a point, from the sun's depth map
// (render/ShadowMap.h: blocks, landmarks and terrain cast), and the contact shade at the foot
// of a wall. Both read the FrameBlock; a receiver's program binds u_shadowMap to
// LOAMAP_TEX_SHADOW (a 1x1 lit map when there is none). Include-only chunk.
#ifndef LOAMAP_SHADOW_GLSL
#define LOAMAP_SHADOW_GLSL
#include "chunks/frame_block.glsl"

uniform highp sampler2DShadow u_shadowMap;

// 1 in full sun .. 1 - strength in shadow. The map covers a disc about the look-at; its outer
// sixth fades to full sun, so the covered region has no edge.
// WITHOUT_SHADOWS: a program for frames without the sun's shadows (render/MapPrograms.h) has no
// code for them.
float loamapSunlight(highp vec3 positionEnu, vec3 normalEnu) {
#ifdef WITHOUT_SHADOWS
    return 1.0;
#endif
    if (u_shadow.x <= 0.0) return 1.0;
    highp float r = length(positionEnu.xy - u_shadowDisc.xy);
    float inside = 1.0 - smoothstep(0.83 * u_shadowDisc.z, u_shadowDisc.z, r);
    if (inside <= 0.0) return 1.0;
    highp vec4 q = u_shadowMatrix * vec4(positionEnu + normalize(normalEnu) * u_shadow.z, 1.0);
    float lit = texture(u_shadowMap, q.xyz); // hardware 2x2 comparison filter
    return 1.0 - u_shadow.x * inside * (1.0 - lit);
}

// Walls darken towards the ground they stand on (the low-end cue, no extra pass): up to
// u_shadow.y at the foot, half of that 4 m up.
float loamapContact(float aboveGroundM, vec3 normalEnu) {
    if (u_shadow.y <= 0.0) return 1.0;
    float wall = 1.0 - smoothstep(0.3, 0.7, abs(normalize(normalEnu).z));
    return 1.0 - u_shadow.y * wall * exp2(-max(aboveGroundM, 0.0) / 4.0);
}

// Lambert lighting as loamapLight with the direct part scaled by `sun`.
vec3 loamapLightSun(vec3 normalEnu, vec3 albedo, float sun) {
    float diffuse = max(dot(normalize(normalEnu), u_lightDirEnu), 0.0);
    return albedo * (u_ambient + (1.0 - u_ambient) * diffuse * sun);
}

// An unlit surface (the ground's paper) in shadow: darkened by the share of light a lit,
// flat surface loses there.
vec3 loamapPaperShadow(vec3 colour, float sun) {
    float up = max(u_lightDirEnu.z, 0.0);
    float full = u_ambient + (1.0 - u_ambient) * up;
    return colour * (u_ambient + (1.0 - u_ambient) * up * sun) / max(full, 1e-3);
}
#endif
