// Distortion zones for the fragment stage (std140, binding LOAMAP_UBO_LANDMARKS; mirror:
// gl::LandmarkBlock in runtime/src/gl/UniformBlocks.h). Include-only chunk.
// Needs interface.h.

layout(std140) uniform LandmarkBlock {
    highp vec4 u_lmCentre[LOAMAP_MAX_LANDMARKS]; // displaced centre x, y (ENU m), radius r, scale s
    highp ivec4 u_lmCount;                       // x: count, y: clip blocks in zones (1/0)
    highp vec4 u_lmParams;                       // x: zeta
};

// Generalized blocks are clipped inside distortion zones instead of displaced (thesis 4.5.2).
// `candidate`: the block's deformation texel w, 1 + the one zone that may clip it (one test a
// fragment) or LOAMAP_ANY_ZONE (every zone).
bool landmarkClips(highp vec2 xyEnu, float candidate) {
    if (u_lmCount.y == 0) return false;
    int one = int(candidate + 0.5) - 1;
    if (one < 0) return false;
    bool single = one < LOAMAP_MAX_LANDMARKS;
    int first = single ? one : 0, end = single ? one + 1 : min(u_lmCount.x, LOAMAP_MAX_LANDMARKS);
    for (int k = first; k < end; ++k) {
        highp vec4 c = u_lmCentre[k];
        if (c.w > 1.0001 && distance(xyEnu, c.xy) < u_lmParams.x * c.w * c.z) return true;
    }
    return false;
}
