// Directional + ambient light (Lambert); the light lives in the FrameBlock. Include-only chunk.
#ifndef LOAMAP_LIGHTING_GLSL
#define LOAMAP_LIGHTING_GLSL
#include "chunks/frame_block.glsl"

// The city's colour programs without depth cues light each vertex, and the fragment stage takes
// the colour as it comes: the city's faces are flat (every corner of one has its normal), so
// the colour is the same, and a software rasterizer sets up and interpolates one input where it
// took two (the colour and the normal).
#ifdef WITHOUT_DEPTH_CUES
#define LIGHT_PER_VERTEX 1
#endif

vec3 loamapLight(vec3 normalEnu, vec3 albedo) {
    float diffuse = max(dot(normalize(normalEnu), u_lightDirEnu), 0.0);
    return albedo * (u_ambient + (1.0 - u_ambient) * diffuse);
}
#endif
