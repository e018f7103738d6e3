// Camera and light for the frame (std140, binding LOAMAP_UBO_FRAME; mirror: gl::FrameBlock in
// runtime/src/gl/UniformBlocks.h). Uploaded once per frame and shared by every program.
// Include-only chunk; include guards let several chunks pull it in.
#ifndef LOAMAP_FRAME_BLOCK_GLSL
#define LOAMAP_FRAME_BLOCK_GLSL
layout(std140) uniform FrameBlock {
    highp mat4 u_viewProj;
    highp vec3 u_eyeEnu;
    highp vec3 u_lightDirEnu; // unit vector towards the light, ENU
    highp float u_ambient;    // ambient term in [0, 1]
    highp vec4 u_fog;         // rgb: fog colour (the sky's horizon), a: distance (m, 0 = none)
    highp mat4 u_shadowMatrix; // ENU -> the sun's depth map (uv, depth in [0, 1])
    highp vec4 u_shadow;       // x: sun shadow strength (0: no map), y: contact strength,
                               // z: normal offset of a lookup (m)
    highp vec4 u_shadowDisc;   // xy: centre, z: radius (m) the map covers
};

// Distance fog of the bent views: clear up to D = u_fog.a, then the far city fades into the
// horizon's colour (63 % at 2 D).
// WITHOUT_FOG: a program for frames without fog (render/MapPrograms.h) has no code for it.
vec3 loamapFog(vec3 colour, highp vec3 positionEnu) {
#ifdef WITHOUT_FOG
    return colour;
#endif
    if (u_fog.a <= 0.0) return colour;
    highp float x = max(distance(positionEnu, u_eyeEnu) / u_fog.a - 1.0, 0.0);
    return mix(colour, u_fog.rgb, 1.0 - exp(-x * x));
}
#endif
