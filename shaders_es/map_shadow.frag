#version 300 es
// The sun's depth map (render/ShadowMap.h): city features cast where the id pass would show
// them (half their contribution or more, not cut by a lens or a landmark's zone). Depth only.
precision highp float;
precision highp int;
#include "interface.h"
#include "chunks/landmark_block.glsl"
#include "chunks/lens.glsl"

in vec3 v_positionEnu;
flat in vec4 v_color;
flat in int v_kind;
flat in float v_clipCandidate;
flat in vec3 v_lens;

void main() {
    float alpha = v_color.a;
    if (v_lens.z >= 0.0) // lenses cut per fragment
        alpha = v_lens.x * lensFragmentAlpha(v_lens.y, int(v_lens.z + 0.5), v_positionEnu.xy);
    if (alpha < 0.5) discard;
    if (v_kind == LOAMAP_KIND_BLOCK && v_clipCandidate > 0.5 && landmarkClips(v_positionEnu.xy, v_clipCandidate)) discard;
}
