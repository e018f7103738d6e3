#version 300 es
// The city's colour, cut per pixel by lenses and landmark zones (chunks/city_colour.glsl).
precision mediump float;
#define CUT_PER_PIXEL 1
#include "chunks/city_colour.glsl"
