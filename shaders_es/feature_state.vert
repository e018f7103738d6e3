#version 300 es
// The feature-state pass: one full-screen triangle over the feature-state target, one fragment
// per feature id (feature_state.frag).
precision highp float;

void main() {
    vec2 ndc = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
    gl_Position = vec4(ndc, 0.0, 1.0);
}
