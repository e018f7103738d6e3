// Per-feature data (thesis Table 4.2) from the feature texture: three RGBA32F texels per id.
//   texel 3*id:   centre x, centre y (ENU m), own height (m), height of the generalized item
//   texel 3*id+1: kind + LOAMAP_PACK_LOA * LOA + LOAMAP_PACK_LAST_LOA * last LOA, style class,
//                 ground height (m), flags (LOAMAP_FEATURE_FLAG_*)
//   texel 3*id+2: generalizes-to (id + 1, 0: none), half width of the footprint's bounds (m),
//                 that parent's LOA, half height of the bounds (m)
// Include-only chunk; needs interface.h.
uniform highp sampler2D u_features;

struct Feature {
    vec2 centreEnu;
    float heightM;
    float parentHeightM;
    int kind;
    int loa;
    int lastLoa;
    int styleClass;
    float groundM; // terrain height under the feature (0 without terrain)
    int flags;
    int parentId; // generalizes-to, -1: none
    vec2 halfSizeM; // of the footprint's bounds
    float radiusM;  // half their diagonal
    int parentLoa;
};

// Texel i of a feature-indexed texture (rows of LOAMAP_FEATURE_TEX_WIDTH texels): shifts, not
// divisions, which a software vertex stage pays dearly for.
ivec2 featureTexelAt(int i) {
    return ivec2(i & (LOAMAP_FEATURE_TEX_WIDTH - 1), i >> LOAMAP_FEATURE_TEX_SHIFT);
}

vec4 featureTexel(int texel) {
    return texelFetch(u_features, featureTexelAt(texel), 0);
}

Feature loadFeature(uint id) {
    int texel = int(id) * 3;
    vec4 a = featureTexel(texel);
    vec4 b = featureTexel(texel + 1);
    vec4 c = featureTexel(texel + 2);
    Feature f;
    f.centreEnu = a.xy;
    f.heightM = a.z;
    f.parentHeightM = a.w;
    int kindLoa = int(b.x + 0.5); // ("packed" is reserved in GLSL ES)
    f.kind = kindLoa % LOAMAP_PACK_LOA;
    f.loa = (kindLoa / LOAMAP_PACK_LOA) % (LOAMAP_PACK_LAST_LOA / LOAMAP_PACK_LOA);
    f.lastLoa = kindLoa / LOAMAP_PACK_LAST_LOA;
    f.styleClass = int(b.y + 0.5);
    f.groundM = b.z;
    f.flags = int(b.w + 0.5);
    f.parentId = int(c.x + 0.5) - 1;
    f.halfSizeM = c.yw;
    f.radiusM = length(c.yw);
    f.parentLoa = int(c.z + 0.5);
    return f;
}
