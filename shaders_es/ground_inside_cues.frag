#version 300 es
// The ground over the pack's extent, with the depth cues (chunks/ground_colour.glsl).
precision mediump float;
#define DEPTH_CUES 1
#include "chunks/ground_colour.glsl"
