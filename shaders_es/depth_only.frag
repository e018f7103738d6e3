#version 300 es
// Terrain into the sun's depth map (render/ShadowMap.h): depth only.
precision mediump float;
void main() {}
