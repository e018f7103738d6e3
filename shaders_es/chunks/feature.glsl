// Per-feature data (thesis Table 4.2) from the feature texture: two RGBA32F texels per id.
//   texel 2*id:   centre x, centre y (ENU m), own height (m), height of the generalized item
//   texel 2*id+1: kind + LOAMAP_PACK_LOA * LOA + LOAMAP_PACK_LAST_LOA * last LOA, style class,
//                 ground height (m), flags (LOAMAP_FEATURE_FLAG_*)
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
};

Feature loadFeature(uint id) {
    int texel = int(id) * 2;
    int width = textureSize(u_features, 0).x;
    vec4 a = texelFetch(u_features, ivec2(texel % width, texel / width), 0);
    vec4 b = texelFetch(u_features, ivec2((texel + 1) % width, (texel + 1) / width), 0);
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
    return f;
}
