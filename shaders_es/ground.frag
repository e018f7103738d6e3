#version 300 es
// The ground beyond the pack's extent (chunks/ground_colour.glsl).
precision mediump float;
#define BEYOND_EXTENT 1
#include "chunks/ground_colour.glsl"
