#version 300 es
// The ground over the pack's extent, no depth cues (chunks/ground_colour.glsl).
precision mediump float;
#include "chunks/ground_colour.glsl"
