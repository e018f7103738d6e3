// Directional + ambient light (Lambert); the light lives in the FrameBlock. Include-only chunk.
#include "chunks/frame_block.glsl"

vec3 loamapLight(vec3 normalEnu, vec3 albedo) {
    float diffuse = max(dot(normalize(normalEnu), u_lightDirEnu), 0.0);
    return albedo * (u_ambient + (1.0 - u_ambient) * diffuse);
}
