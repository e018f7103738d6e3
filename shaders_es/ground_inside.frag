#version 300 es
// The ground over the pack's extent, built in variants without what a frame does not use
// (chunks/ground_colour.glsl, MapPrograms).
precision mediump float;
#include "chunks/ground_colour.glsl"
