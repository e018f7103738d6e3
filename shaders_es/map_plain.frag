#version 300 es
// The city's colour where nothing cuts per pixel: no discard, so early depth rejection holds.
// Built in variants without what a frame does not use (chunks/city_colour.glsl, MapPrograms).
precision mediump float;
#include "chunks/city_colour.glsl"
