#version 300 es
// Id pass for terrain: RGB = feature id, A the pack (as map_ids.frag).
precision highp float;
precision highp int;
in vec3 v_normalEnu;
in float v_heightM;
in float v_levelM;
flat in float v_flatLevelM;
flat in uint v_featureId;
in float v_wall;
uniform int u_idPack; // the pack's place among the frame's packs (0: the first)
out vec4 o_id;
void main() {
    uint id = v_featureId;
    o_id = vec4(float((id >> 16) & 255u), float((id >> 8) & 255u), float(id & 255u),
                float(255 - u_idPack)) / 255.0;
}
