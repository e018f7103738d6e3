#version 300 es
// Marker images: the app's premultiplied RGBA, un-premultiplied for the overlay's
// source-alpha blend.
precision mediump float;

uniform highp sampler2D u_image;

in vec2 v_uv;
in float v_opacity;
out vec4 o_color;

void main() {
    vec4 c = texture(u_image, v_uv);
    if (c.a <= 0.004) discard;
    o_color = vec4(c.rgb / c.a, c.a * v_opacity);
}
