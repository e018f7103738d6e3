// Distortion zones for the fragment stage (std140, binding LOAMAP_UBO_LANDMARKS; mirror:
// gl::LandmarkBlock in runtime/src/gl/UniformBlocks.h). Include-only chunk.
// Needs interface.h.

layout(std140) uniform LandmarkBlock {
    highp vec4 u_lmCentre[LOAMAP_MAX_LANDMARKS]; // displaced centre x, y (ENU m), radius r, scale s
    highp ivec4 u_lmCount;                       // x: count, y: clip blocks in zones (1/0)
    highp vec4 u_lmParams;                       // x: zeta
};

// Generalized blocks are clipped inside distortion zones instead of displaced (thesis 4.5.2).
bool landmarkClips(highp vec2 xyEnu) {
    if (u_lmCount.y == 0) return false;
    for (int k = 0; k < LOAMAP_MAX_LANDMARKS; ++k) {
        if (k >= u_lmCount.x) break;
        highp vec4 c = u_lmCentre[k];
        if (c.w > 1.0001 && distance(xyEnu, c.xy) < u_lmParams.x * c.w * c.z) return true;
    }
    return false;
}
