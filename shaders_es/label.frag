#version 300 es
// Labels: one pass for fill and halo from the signed-distance atlas (FreeType's SDF: 0.5 on
// the outline, inside above). v_pxPerUnit converts the texel value to screen pixels of
// distance, so edges stay a pixel wide at every size and pixel ratio.
precision mediump float;

uniform highp sampler2D u_atlas;
uniform float u_haloPx;

in vec2 v_uv;
in float v_opacity;
in float v_pxPerUnit;
in vec4 v_fill;
in vec4 v_halo;
out vec4 o_color;

void main() {
    float d = (texture(u_atlas, v_uv).r - 0.5) * v_pxPerUnit; // screen px, inside > 0
    float fill = clamp(d + 0.5, 0.0, 1.0);
    float halo = clamp(d + u_haloPx + 0.5, 0.0, 1.0);
    vec4 c = mix(vec4(v_halo.rgb, v_halo.a * halo), vec4(v_fill.rgb, v_fill.a), fill);
    c.a *= v_opacity;
    if (c.a <= 0.004) discard;
    o_color = c;
}
