#version 300 es
// The city's colour where nothing cuts per pixel: no discard, so early depth rejection holds;
// no depth cues (chunks/city_colour.glsl).
precision mediump float;
#include "chunks/city_colour.glsl"
