// The non-linear view's curve (std140, binding LOAMAP_UBO_BEND; mirror: gl::BendBlock in
// runtime/src/gl/UniformBlocks.h), read by the projection and by the LOA choice of the bent
// ground. Include-only chunk with an include guard.
#ifndef LOAMAP_BEND_BLOCK_GLSL
#define LOAMAP_BEND_BLOCK_GLSL
layout(std140) uniform BendBlock {
    highp int u_bendEnabled;
    highp vec3 u_bendOrigin;  // o, on the ground
    highp vec3 u_bendForward; // f̂, flattened camera forward
    highp vec4 u_bendParams;  // s0, R, alpha (>= 0), sigma (-1 bird's-eye, +1 pedestrian)
};

// The snap of the bent ground: 0 up to the focus distance s0, rising to 1 over the first
// quarter of the arc, so the far city the bend lifts into view shows one LOA, not two
// cross-fading (the C++ twin: loa::bentSnap).
float bentSnap(highp vec2 groundEnu) {
#ifdef WITHOUT_BEND
    return 0.0;
#endif
    if (u_bendEnabled == 0 || u_bendParams.z <= 0.0) return 0.0;
    highp float d = dot(groundEnu - u_bendOrigin.xy, u_bendForward.xy);
    return clamp((d - u_bendParams.x) / max(0.25 * u_bendParams.y * u_bendParams.z, 1.0), 0.0, 1.0);
}
#endif
