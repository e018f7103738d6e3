// Camera and light for the frame (std140, binding LOAMAP_UBO_FRAME; mirror: gl::FrameBlock in
// runtime/src/gl/UniformBlocks.h). Uploaded once per frame and shared by every program.
// Include-only chunk; include guards let several chunks pull it in.
#ifndef LOAMAP_FRAME_BLOCK_GLSL
#define LOAMAP_FRAME_BLOCK_GLSL
layout(std140) uniform FrameBlock {
    highp mat4 u_viewProj;
    highp vec3 u_eyeEnu;
    highp vec3 u_lightDirEnu; // unit vector towards the light, ENU
    highp float u_ambient;    // ambient term in [0, 1]
};
#endif
