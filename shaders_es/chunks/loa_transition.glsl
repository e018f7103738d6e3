// Deformation 1 of 3: LOA selection and transition (thesis 3.9.3), then the generalization
// lenses (thesis 3.9.2). Include-only chunk.
// contribution(d) rises linearly from d_start to d_fullStart, is 1 to d_fullEnd and falls to 0
// at d_end; d is the distance from the reference (the eye, or the focus point: LodReference)
// to the object's ground centre (its centre at its ground height: on a 1,000 m plateau too).
// Needs interface.h. The ranges live in LoaBlock (std140, binding LOAMAP_UBO_LOA; mirror:
// gl::LoaBlock in runtime/src/gl/UniformBlocks.h); the C++ twin of loaContribution is
// loa::contribution (runtime/src/loa/LoaSelection.cpp), compared by transform feedback.
layout(std140) uniform LoaBlock {
    highp vec4 u_loaRange[LOAMAP_MAX_LOAS]; // d_start, d_fullStart, d_fullEnd, d_end
    highp int u_loaCount;
    highp int u_transition; // LOAMAP_LOA_TRANSITION_*
    highp float u_snap;     // 0: cross-fade .. 1: only the dominant LOA (eased at rest)
    highp vec4 u_loaReference; // xyz: where LOA distances are measured from
};
#include "chunks/lens.glsl"
#include "chunks/bend_block.glsl"
// Everything the LOA choice decides about a feature is the same for all its vertices, so it is
// computed once per feature and frame (feature_state.frag, into the feature-state texture)
// and the vertex stage only reads it (chunks/feature_state.glsl).
struct LoaState {
    vec3 positionEnu;
    float alpha; // 0 = not drawn (per fragment lenses: the most any fragment can get)
    float alphaDist; // the distance's alpha, before the lenses
    int lensMember;  // per fragment lenses: bit i when lens i shows this feature's LOA, else -1
    float contribution; // buildings and blocks: their LOA's share after the lenses (vertical
                        // transition: how far they have grown or sunk)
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
    for (int i = 0; i < min(u_loaCount, LOAMAP_MAX_LOAS); ++i) {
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
    for (int i = max(first, 0); i <= min(last, LOAMAP_MAX_LOAS - 1); ++i)
        c += loaContribution(u_loaRange[i], d);
    return min(c, 1.0);
}

// The footprint box (centre, half size) of the feature's ancestor at LOA `level` along the
// generalizes-to relation; the feature's own when it is at or above `level` or has none.
vec4 ancestorBox(Feature f, int level) {
    vec4 box = vec4(f.centreEnu, f.halfSizeM);
    int loa = f.loa, parent = f.parentId, parentLoa = f.parentLoa;
    for (int k = 0; k < LOAMAP_MAX_LOAS; ++k) {
        if (loa >= level || parent < 0 || parentLoa <= loa) break;
        vec4 a = featureTexel(parent * 3);
        vec4 c = featureTexel(parent * 3 + 2);
        box = vec4(a.xy, c.yw);
        loa = parentLoa;
        parent = int(c.x + 0.5) - 1;
        parentLoa = int(c.z + 0.5);
    }
    return box;
}

// Lens i's weight for a whole box: 1 when the box may touch the shape. The distance is
// 1-Lipschitz, so each ninth of the box lies within its centre's distance minus its half
// diagonal: 3 x 3 samples leave a third of the slack of one at the centre.
float lensBoxWeight(int i, vec4 box) {
    // Far from the lens (most features): the centre alone shows that no point of the box is
    // within the soft edge, and the nine samples would say 0 too.
    float soft = u_lensShape[i].z;
    if (lensDistance(i, box.xy) - length(box.zw) > soft) return 0.0;
    vec2 q = box.zw / 3.0; // half size of a ninth
    float d = 1e30;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x)
            d = min(d, lensDistance(i, box.xy + 2.0 * q * vec2(float(x), float(y))));
    float s = d - length(q);
    if (soft <= 0.0) return s <= 0.0 ? 1.0 : 0.0;
    return clamp(1.0 - s / soft, 0.0, 1.0);
}

// Bit i: lens i's LOA is one this feature shows (buildings and blocks their own LOA, shared
// features any of their span).
int lensMembership(Feature f, bool ownLoaOnly) {
    int member = 0;
    for (int i = 0; i < lensCount(); ++i) {
        int l = int(u_lensShape[i].y + 0.5);
        if (ownLoaOnly ? l == f.loa : l >= f.loa && l <= f.lastLoa) member |= 1 << i;
    }
    return member;
}

// Per feature (LensCut::Feature): lens i weighs the whole feature by the footprint box of its
// ancestor at the coarser of the distance's dominant LOA and the lens' LOA, so a block and the
// buildings it generalizes make one decision: where the block goes out its buildings come in,
// and no building is cut. Shared features (roads, areas) are judged by their centre, a
// landmark by its own box.
float lensFeatureAlpha(float alphaDist, Feature f, int dom, int member, bool blockLike) {
    float taken = 0.0, shown = 0.0;
    for (int i = 0; i < lensCount(); ++i) {
        int l = int(u_lensShape[i].y + 0.5);
        float w = blockLike ? lensBoxWeight(i, ancestorBox(f, max(dom, l)))
                  : f.kind == LOAMAP_KIND_LANDMARK ? lensBoxWeight(i, vec4(f.centreEnu, f.halfSizeM))
                                                   : lensWeight(i, f.centreEnu, 0.0);
        w *= 1.0 - taken;
        if ((member & (1 << i)) != 0) shown += w;
        taken += w;
    }
    return alphaDist * (1.0 - taken) + shown;
}

// Per fragment (LensCut::Fragment): bit i when lens i reaches some fragment of the feature
// (its own disc touches the lens or its soft edge).
int lensesTouching(Feature f) {
    int touching = 0;
    for (int i = 0; i < lensCount(); ++i) {
        if (lensWeight(i, f.centreEnu, f.radiusM) > 0.0) touching |= 1 << i;
    }
    return touching;
}

// The lenses over a feature whose distance alpha is `alpha`: the alpha to draw it with.
void applyLenses(inout LoaState s, Feature f, int dom, bool blockLike) {
    s.alphaDist = s.alpha;
    s.lensMember = -1;
#ifdef WITHOUT_LENS_STATE // a frame without lenses (render/MapPrograms.h): no code for them
    return;
#endif
    if (u_lensCount.x == 0) return;
    int member = lensMembership(f, blockLike);
    if (u_lensCount.y == 1) { // per fragment: the fragment stage weighs, the vertex stage culls
        int touching = lensesTouching(f);
        if (touching == 0) return; // no lens reaches it: the distance decides, as without lenses
        s.lensMember = member;
        if ((member & touching) != 0) s.alpha = 1.0; // some fragments may be shown in full
        return;
    }
    s.alpha = lensFeatureAlpha(s.alpha, f, dom, member, blockLike);
}

// The per-feature state: alpha (and its parts), from the distance of the feature's ground
// centre to the reference and the lenses over it.
LoaState featureLoaState(Feature f, vec3 referenceEnu) {
    LoaState s;
    s.positionEnu = vec3(0.0);
    s.alphaDist = 0.0;
    s.lensMember = -1;
    s.contribution = 0.0;
    float d = distance(referenceEnu, vec3(f.centreEnu, f.groundM)); // to its ground, not height 0
    int dom = dominantLoa(d);
    float snap = max(u_snap, bentSnap(f.centreEnu)); // the bent far city: one LOA
    if (f.kind != LOAMAP_KIND_BUILDING && f.kind != LOAMAP_KIND_BLOCK) {
        // Flat or shared features fade (no vertical growth), except towards a neighbouring
        // version of themselves: that swap happens where the dominant LOA changes.
        bool finer = (f.flags & LOAMAP_FEATURE_FLAG_FINER) != 0;
        bool coarser = (f.flags & LOAMAP_FEATURE_FLAG_COARSER) != 0;
        float snapped = (dom >= f.loa && dom <= f.lastLoa) ? 1.0 : 0.0;
        float fading = (dom < f.loa && finer || dom > f.lastLoa && coarser)
                           ? 0.0
                           : spanContribution(finer ? 0 : f.loa, coarser ? u_loaCount - 1 : f.lastLoa, d);
        s.alpha = mix(fading, snapped, snap);
        applyLenses(s, f, dom, false);
        return s;
    }
    float c = loaContribution(u_loaRange[f.loa], d);
    s.alpha = mix(c, dom == f.loa ? 1.0 : 0.0, snap); // the snap eases to the dominant LOA
    applyLenses(s, f, dom, true);
    s.contribution = s.lensMember < 0 ? s.alpha : s.alphaDist;
    // The vertical transition shows a building or block whole (it grows or sinks instead).
    if (u_transition == LOAMAP_LOA_TRANSITION_VERTICAL && s.lensMember < 0)
        s.alpha = s.contribution > 0.0 ? 1.0 : 0.0;
    return s;
}

// The vertical transition's growth (thesis 3.9.3), per vertex: appearing items grow from the
// ground, disappearing ones shrink to the height of the item they generalize to.
// WITHOUT_GROWTH: a program for the alpha transition (render/MapPrograms.h) has no code for it.
vec3 loaPosition(vec3 positionEnu, Feature f, LoaState s, vec3 referenceEnu) {
#ifdef WITHOUT_GROWTH
    return positionEnu;
#else
    if (u_transition != LOAMAP_LOA_TRANSITION_VERTICAL || s.lensMember >= 0 ||
        f.kind != LOAMAP_KIND_BUILDING && f.kind != LOAMAP_KIND_BLOCK)
        return positionEnu;
    float d = distance(referenceEnu, vec3(f.centreEnu, f.groundM));
    vec4 r = u_loaRange[f.loa];
    float c = s.contribution;
    float ratio = 1.0;
    if (d < r.y) ratio = c;                                   // appearing: grow from the ground
    else if (d > r.z && f.heightM > 0.0)                      // disappearing: shrink to
        ratio = mix(f.parentHeightM, f.heightM, c) / f.heightM; // the generalized item
    return vec3(positionEnu.xy, f.groundM + (positionEnu.z - f.groundM) * ratio);
#endif
}
