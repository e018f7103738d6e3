#version 300 es
precision highp float;
#include "interface.h"
#include "chunks/lighting.glsl"
#include "chunks/shadow.glsl"

uniform int u_terrainStyle;   // LOAMAP_TERRAIN_*
uniform vec3 u_ramp[LOAMAP_TERRAIN_RAMP_SIZE];       // colour ramp, low to high
uniform vec2 u_heightRangeM;  // min, max of the terrain
uniform vec2 u_isoBaseStepM;  // isovalue base and step
uniform int u_indexEvery;     // every k-th isoline is an index contour (0: none)
uniform int u_drape;          // 1: roads and areas come from the drape texture
uniform sampler2D u_drapeTex; // their top view: colour premultiplied, coverage in alpha
uniform vec4 u_drapeBoundsM;  // x0, y0, x1, y1 it covers

in vec3 v_normalEnu;
in float v_heightM;
in float v_shownM;
in float v_levelM;
flat in float v_flatLevelM;
flat in highp uint v_featureId;
in float v_wall;
in vec2 v_groundXY;
out vec4 o_color;

vec3 ramp(float h) {
    float t = clamp((h - u_heightRangeM.x) / max(u_heightRangeM.y - u_heightRangeM.x, 1.0), 0.0, 1.0) * float(LOAMAP_TERRAIN_RAMP_SIZE - 1);
    int i = int(min(floor(t), float(LOAMAP_TERRAIN_RAMP_SIZE - 2)));
    return mix(u_ramp[i], u_ramp[i + 1], t - float(i));
}

void main() {
    vec3 n = normalize(v_normalEnu);
    float sun = loamapSunlight(vec3(v_groundXY, v_shownM), n);
    vec3 colour;
    if (u_terrainStyle == LOAMAP_TERRAIN_SHADED) {
        colour = loamapLightSun(n, vec3(0.86), sun);
    } else if (u_terrainStyle == LOAMAP_TERRAIN_HYPSOMETRIC) {
        colour = loamapLightSun(n, ramp(v_heightM), sun);
    } else if (u_terrainStyle == LOAMAP_TERRAIN_TINTED) {
        colour = loamapLightSun(n, ramp(v_flatLevelM), sun) * (v_wall > 0.5 ? 0.8 : 1.0);
    } else {
        // Tanaka: treads mid grey; walls lit when facing the north-west light, black otherwise.
        float facing = dot(normalize(n.xy + vec2(1e-6)), normalize(vec2(-1.0, 1.0)));
        colour = v_wall > 0.5 ? vec3(mix(0.08, 0.97, step(0.0, facing))) : vec3(0.62);
        colour = loamapPaperShadow(colour, sun);
    }
    if (u_indexEvery > 0 && v_wall > 0.5) {
        float k = floor((v_flatLevelM - u_isoBaseStepM.x) / u_isoBaseStepM.y + 0.5);
        if (mod(k, float(u_indexEvery)) < 0.5) colour *= 0.55; // index contours stand out
    }
    if (u_drape == 1) {
        // The map lies on the surface that is drawn: treads and risers alike.
        vec2 uv = (v_groundXY - u_drapeBoundsM.xy) / (u_drapeBoundsM.zw - u_drapeBoundsM.xy);
        if (all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0)))) {
            vec4 d = texture(u_drapeTex, uv);
            colour = colour * (1.0 - d.a) +
                     loamapPaperShadow(d.rgb, sun) * (v_wall > 0.5 ? 0.8 : 1.0); // premultiplied
        }
    }
    o_color = vec4(colour, 1.0);
}
