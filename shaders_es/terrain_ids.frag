#version 300 es
// Id pass for terrain: RGB = feature id (as map_ids.frag).
precision highp float;
precision highp int;
in vec3 v_normalEnu;
in float v_heightM;
in float v_levelM;
flat in float v_flatLevelM;
flat in uint v_featureId;
in float v_wall;
out vec4 o_id;
void main() {
    uint id = v_featureId;
    o_id = vec4(float((id >> 16) & 255u), float((id >> 8) & 255u), float(id & 255u), 255.0) / 255.0;
}
