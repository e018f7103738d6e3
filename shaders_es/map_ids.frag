#version 300 es
// Id pass for picking: RGB = the 24-bit feature id (R the high byte), A = (255 - the pack's
// place among the frame's packs) / 255 (the first pack: 1; nothing drawn: 0). Translucent
// fragments below half contribution are skipped, so the id buffer shows the dominant LOA.
precision highp float;
precision highp int;
#include "interface.h"
#include "chunks/landmark_block.glsl"
#include "chunks/lens.glsl"

in vec3 v_normalEnu;
in vec3 v_positionEnu;
flat in vec4 v_color;
flat in uint v_featureId;
flat in int v_kind;
flat in float v_clipCandidate;
flat in vec3 v_lens;
uniform int u_idPack; // the pack's place among the frame's packs (0: the first)
out vec4 o_id;

void main() {
    float alpha = v_color.a;
    if (v_lens.z >= 0.0) // lenses cut per fragment
        alpha = v_lens.x * lensFragmentAlpha(v_lens.y, int(v_lens.z + 0.5), v_positionEnu.xy);
    if (alpha < 0.5) discard;
    if (v_kind == LOAMAP_KIND_BLOCK && v_clipCandidate > 0.5 && landmarkClips(v_positionEnu.xy, v_clipCandidate)) discard;
    uint id = v_featureId;
    o_id = vec4(float((id >> 16) & 255u), float((id >> 8) & 255u), float(id & 255u),
                float(255 - u_idPack)) / 255.0;
}
