#version 300 es
#include "interface.h"
// The feature-state pass: each fragment is one feature id (x + LOAMAP_FEATURE_TEX_WIDTH * y)
// and computes what the LOA choice and the lenses decide for it this frame (alpha, growth,
// lens membership), once instead of at every vertex. Layout: chunks/feature_state.glsl.
precision highp float;
precision highp int;
#include "chunks/feature.glsl"
#include "chunks/loa_transition.glsl"

uniform int u_featureCount;
layout(location = 0) out uvec4 o_state;

uint unorm16(float v) { return uint(round(clamp(v, 0.0, 1.0) * 65535.0)); }

void main() {
    int id = int(gl_FragCoord.y) * LOAMAP_FEATURE_TEX_WIDTH + int(gl_FragCoord.x);
    if (id >= u_featureCount) {
        o_state = uvec4(0u);
        return;
    }
    LoaState s = featureLoaState(loadFeature(uint(id)), u_loaReference.xyz);
    o_state = uvec4(unorm16(s.alpha), unorm16(s.contribution), unorm16(s.alphaDist),
                    s.lensMember < 0 ? 0u : (uint(s.lensMember) & 255u) | 256u);
}
