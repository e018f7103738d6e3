// Per-feature data (thesis Table 4.2) from the feature texture: two RGBA32F texels per id.
//   texel 2*id:   centre x, centre y (ENU m), own height (m), height of the generalized item
//   texel 2*id+1: kind, LOA, last LOA, style class
// Include-only chunk.
uniform highp sampler2D u_features;

struct Feature {
    vec2 centreEnu;
    float heightM;
    float parentHeightM;
    int kind;
    int loa;
    int lastLoa;
    int styleClass;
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
    f.kind = int(b.x + 0.5);
    f.loa = int(b.y + 0.5);
    f.lastLoa = int(b.z + 0.5);
    f.styleClass = int(b.w + 0.5);
    return f;
}
