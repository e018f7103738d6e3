#version 300 es
#include "interface.h"
// Marker images: quads placed on the CPU in window pixels (y down) with their atlas
// coordinates and opacity.
precision highp float;

layout(location = LOAMAP_ATTR_POSITION) in vec2 a_positionPx;
layout(location = LOAMAP_ATTR_NORMAL) in vec2 a_uv;
layout(location = LOAMAP_ATTR_COLOR) in float a_opacity;

uniform vec2 u_viewportPx;

out vec2 v_uv;
out float v_opacity;

void main() {
    v_uv = a_uv;
    v_opacity = a_opacity;
    gl_Position = vec4(a_positionPx.x / u_viewportPx.x * 2.0 - 1.0, 1.0 - a_positionPx.y / u_viewportPx.y * 2.0, 0.0, 1.0);
}
