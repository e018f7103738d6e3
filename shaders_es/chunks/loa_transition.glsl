// Deformation 1 of 3: LOA selection and transition (thesis 3.9.3). Include-only chunk.
// contribution(d) rises linearly from d_start to d_fullStart, is 1 to d_fullEnd and falls to 0
// at d_end; d is the distance from the camera to the object's ground centre (its centre at
// its ground height: on a 1,000 m plateau too).
// Needs interface.h. The ranges live in LoaBlock (std140, binding LOAMAP_UBO_LOA; mirror:
// gl::LoaBlock in runtime/src/gl/UniformBlocks.h); the C++ twin of loaContribution is
// loa::contribution (runtime/src/loa/LoaSelection.cpp), compared by transform feedback.
layout(std140) uniform LoaBlock {
    highp vec4 u_loaRange[LOAMAP_MAX_LOAS]; // d_start, d_fullStart, d_fullEnd, d_end
    highp int u_loaCount;
    highp int u_transition; // LOAMAP_LOA_TRANSITION_*
    highp float u_snap;     // 0: cross-fade .. 1: only the dominant LOA (eased at rest)
};
struct LoaState {
    vec3 positionEnu;
    float alpha; // 0 = not drawn
};

float loaContribution(vec4 r, float d) {
    if (d < r.x || d > r.w) return 0.0;
    if (d < r.y) return (d - r.x) / max(r.y - r.x, 1e-3);
    if (d <= r.z) return 1.0;
    return (r.w - d) / max(r.w - r.z, 1e-3);
}

// The LOA with the largest contribution at d (ties: the finer one).
int dominantLoa(float d) {
    int best = 0;
    float bestC = -1.0;
    for (int i = 0; i < LOAMAP_MAX_LOAS; ++i) {
        if (i >= u_loaCount) break;
        float c = loaContribution(u_loaRange[i], d);
        if (c > bestC + 1e-6) {
            bestC = c;
            best = i;
        }
    }
    return best;
}

// A feature stored once for the LOAs loa..lastLoa (a road, an area, a landmark: pack format
// v4): the sum of their contributions (adjacent ranges cross-fade to a sum of 1), so it is
// opaque wherever one of its LOAs is fully shown and fades with the first and the last.
float spanContribution(int first, int last, float d) {
    float c = 0.0;
    for (int i = 0; i < LOAMAP_MAX_LOAS; ++i)
        if (i >= first && i <= last) c += loaContribution(u_loaRange[i], d);
    return min(c, 1.0);
}

LoaState loaTransition(vec3 positionEnu, Feature f, vec3 eyeEnu) {
    LoaState s;
    s.positionEnu = positionEnu;
    float d = distance(eyeEnu, vec3(f.centreEnu, f.groundM)); // to its ground, not to height 0
    int dom = dominantLoa(d);
    if (f.kind != LOAMAP_KIND_BUILDING && f.kind != LOAMAP_KIND_BLOCK) {
        // Flat or shared features fade (no vertical growth), except towards a neighbouring
        // version of themselves: that swap happens where the dominant LOA changes.
        bool finer = (f.flags & LOAMAP_FEATURE_FLAG_FINER) != 0;
        bool coarser = (f.flags & LOAMAP_FEATURE_FLAG_COARSER) != 0;
        float snapped = (dom >= f.loa && dom <= f.lastLoa) ? 1.0 : 0.0;
        float fading = (dom < f.loa && finer || dom > f.lastLoa && coarser)
                           ? 0.0
                           : spanContribution(finer ? 0 : f.loa, coarser ? u_loaCount - 1 : f.lastLoa, d);
        s.alpha = mix(fading, snapped, u_snap);
        return s;
    }
    float c = loaContribution(u_loaRange[f.loa], d);
    c = mix(c, dom == f.loa ? 1.0 : 0.0, u_snap); // the snap eases to the dominant LOA
    if (u_transition == LOAMAP_LOA_TRANSITION_VERTICAL) {
        vec4 r = u_loaRange[f.loa];
        float ratio = 1.0;
        if (d < r.y) ratio = c;                                   // appearing: grow from the ground
        else if (d > r.z && f.heightM > 0.0)                      // disappearing: shrink to
            ratio = mix(f.parentHeightM, f.heightM, c) / f.heightM; // the generalized item
        s.positionEnu.z = f.groundM + (positionEnu.z - f.groundM) * ratio; // relative to the ground
        s.alpha = c > 0.0 ? 1.0 : 0.0;
    } else {
        s.alpha = c;
    }
    return s;
}
