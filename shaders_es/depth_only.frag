#version 300 es
// Into the sun's depth map (render/ShadowMap.h): depth only, no discard (the terrain, and the
// city's casters no lens or landmark zone cuts per pixel).
precision mediump float;
void main() {}
