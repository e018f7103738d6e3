// Generalization lenses (thesis 3.9.2): regions where a lens' LOA replaces the one
// the distance picks. Include-only chunk, in the vertex stage (per feature) and the fragment
// stages (LensCut::Fragment). Needs interface.h.
// The lenses live in LensBlock (std140, binding LOAMAP_UBO_LENS; mirror: gl::LensBlock in
// runtime/src/gl/UniformBlocks.h), sorted by priority, highest first. A circle is analytic; a
// polygon or buffered polyline is a signed distance field (metres, negative inside) of
// LOAMAP_LENS_FIELD_TEXELS^2 texels over a rectangle, read with bilinear filtering, so edges
// are smooth at any zoom; all fields share one texture, one slot of rows each. The C++ twin
// is runtime/src/lens/LensField.cpp (fieldDistance).
#ifndef LOAMAP_LENS_GLSL
#define LOAMAP_LENS_GLSL
layout(std140) uniform LensBlock {
    highp vec4 u_lensShape[LOAMAP_MAX_LENSES]; // kind (0 circle, 1 field), LOA, soft m, radius m
    highp vec4 u_lensPlace[LOAMAP_MAX_LENSES]; // translation x, y (m), field slot, 0
    highp vec4 u_lensRect[LOAMAP_MAX_LENSES];  // field rectangle x0, y0, x1, y1 (shape frame)
    highp ivec4 u_lensCount;                   // lenses, 1 when cut per fragment, 0, 0
};
uniform highp sampler2D u_lensFields;

// The loops over the lenses run to the count, not to LOAMAP_MAX_LENSES with a break: a software
// rasterizer unrolls a constant loop and runs every iteration's code, masked.
int lensCount() { return min(u_lensCount.x, LOAMAP_MAX_LENSES); }

// Signed distance (m) from p (ENU) to lens i's shape. Beyond the field's rectangle the
// distance to it is added: the rectangle's margin makes that exact where it matters.
highp float lensDistance(int i, highp vec2 p) {
    highp vec2 q = p - u_lensPlace[i].xy;
    if (u_lensShape[i].x < 0.5) return length(q) - u_lensShape[i].w;
    highp vec4 r = u_lensRect[i];
    highp vec2 c = clamp(q, r.xy, r.zw);
    highp float n = float(LOAMAP_LENS_FIELD_TEXELS);
    highp vec2 t = clamp((c - r.xy) / (r.zw - r.xy) * n, vec2(0.5), vec2(n - 0.5));
    highp vec2 uv = vec2(t.x / n, (u_lensPlace[i].z * n + t.y) / (n * float(LOAMAP_MAX_LENSES)));
    return textureLod(u_lensFields, uv, 0.0).r + distance(q, c);
}

// 1 where a disc of `radius` about p touches lens i, falling to 0 over its soft edge.
highp float lensWeight(int i, highp vec2 p, highp float radius) {
    highp float s = lensDistance(i, p) - radius;
    highp float soft = u_lensShape[i].z;
    if (soft <= 0.0) return s <= 0.0 ? 1.0 : 0.0;
    return clamp(1.0 - s / soft, 0.0, 1.0);
}

// Front to back over the lenses by priority: each takes what the ones above left and shows its
// LOA there (bit i of `member`: the feature belongs to lens i's LOA); the distance's choice
// keeps the rest. Per fragment (LensCut::Fragment): the weights at the fragment's ground point.
highp float lensFragmentAlpha(highp float alphaDist, int member, highp vec2 p) {
    highp float taken = 0.0, shown = 0.0;
    for (int i = 0; i < lensCount(); ++i) {
        highp float w = (1.0 - taken) * lensWeight(i, p, 0.0);
        if ((member & (1 << i)) != 0) shown += w;
        taken += w;
    }
    return alphaDist * (1.0 - taken) + shown;
}
#endif
