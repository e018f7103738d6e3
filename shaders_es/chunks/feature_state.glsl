// The per-feature LOA state computed once a frame by feature_state.frag (chunks/
// loa_transition.glsl: featureLoaState), read per vertex: one RGBA16UI texel per feature id,
// LOAMAP_FEATURE_TEX_WIDTH texels a row:
//   r alpha, g contribution, b distance alpha (each * 65535), a lens membership | 256 when the
//   fragment stage weighs the lenses (0: it does not).
// Include-only chunk; needs chunks/loa_transition.glsl.
uniform highp usampler2D u_featureState;

LoaState loadFeatureState(uint id) {
    int i = int(id);
    uvec4 t = texelFetch(u_featureState, featureTexelAt(i), 0);
    LoaState s;
    s.positionEnu = vec3(0.0);
    s.alpha = float(t.r) / 65535.0;
    s.contribution = float(t.g) / 65535.0;
    s.alphaDist = float(t.b) / 65535.0;
    s.lensMember = (t.a & 256u) != 0u ? int(t.a & 255u) : -1;
    return s;
}
