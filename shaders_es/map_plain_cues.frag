#version 300 es
// The city's colour where nothing cuts per pixel, with the depth cues (chunks/city_colour.glsl).
precision mediump float;
#define DEPTH_CUES 1
#include "chunks/city_colour.glsl"
