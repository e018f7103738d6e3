// Deformation 1 of 3: LOA selection and transition (thesis 3.9.3). Include-only chunk.
// contribution(d) rises linearly from d_start to d_fullStart, is 1 to d_fullEnd and falls to 0
// at d_end; d is the distance from the camera to the object's ground centre.
// Needs interface.h. The ranges live in LoaBlock (std140, binding LOAMAP_UBO_LOA; mirror:
// gl::LoaBlock in runtime/src/gl/UniformBlocks.h); the C++ twin of loaContribution is
// loa::contribution (runtime/src/loa/LoaSelection.cpp), compared by transform feedback.
layout(std140) uniform LoaBlock {
    highp vec4 u_loaRange[LOAMAP_MAX_LOAS]; // d_start, d_fullStart, d_fullEnd, d_end
    highp int u_loaCount;
    highp int u_transition; // LOAMAP_LOA_TRANSITION_*
    highp int u_snap;       // 1: only the dominant LOA, no blending
};
uniform int u_tileLoa; // LOA of the tile being drawn (per draw call)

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

LoaState loaTransition(vec3 positionEnu, Feature f, vec3 eyeEnu) {
    LoaState s;
    s.positionEnu = positionEnu;
    float d = distance(eyeEnu, vec3(f.centreEnu, 0.0));
    int dom = dominantLoa(d);
    if (f.lastLoa > f.loa) {
        // Shared by several LOAs (roads, areas, landmarks): drawn once, from the tile of
        // min(dominant, last); fades with its last LOA beyond that.
        int from = min(dom, f.lastLoa);
        s.alpha = (u_tileLoa != from) ? 0.0
                  : (dom <= f.lastLoa ? 1.0 : loaContribution(u_loaRange[f.lastLoa], d));
        if (u_snap == 1 && dom > f.lastLoa) s.alpha = 0.0;
        return s;
    }
    float c = loaContribution(u_loaRange[f.loa], d);
    if (u_snap == 1) c = (dom == f.loa) ? 1.0 : 0.0;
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
