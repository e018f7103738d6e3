#version 300 es
// The ground over the pack's extent, built with and without the depth cues and the fog
// (chunks/ground_colour.glsl, MapPrograms).
precision mediump float;
#include "chunks/ground_colour.glsl"
