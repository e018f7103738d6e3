#version 300 es
#include "interface.h"
// Labels: glyph quads placed on the CPU in window pixels (y down), each corner with
// its atlas coordinate, the label's opacity, the glyph's screen px per SDF unit and its
// fill and halo colours (text, POI names and icons differ).
precision highp float;

layout(location = LOAMAP_ATTR_POSITION) in vec2 a_positionPx;
layout(location = LOAMAP_ATTR_NORMAL) in vec2 a_uv;
layout(location = LOAMAP_ATTR_COLOR) in vec2 a_opacityScale;
layout(location = LOAMAP_ATTR_FEATURE) in vec4 a_fill;
layout(location = LOAMAP_ATTR_QUANTIZED) in vec4 a_halo;

uniform vec2 u_viewportPx;

out vec2 v_uv;
out float v_opacity;
out float v_pxPerUnit;
out vec4 v_fill;
out vec4 v_halo;

void main() {
    v_uv = a_uv;
    v_opacity = a_opacityScale.x;
    v_pxPerUnit = a_opacityScale.y;
    v_fill = a_fill;
    v_halo = a_halo;
    gl_Position = vec4(a_positionPx.x / u_viewportPx.x * 2.0 - 1.0, 1.0 - a_positionPx.y / u_viewportPx.y * 2.0, 0.0, 1.0);
}
