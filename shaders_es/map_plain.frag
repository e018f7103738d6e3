#version 300 es
// The city's colour where nothing cuts per pixel: no discard, so early depth rejection holds;
// built with and without the depth cues and the fog (chunks/city_colour.glsl, MapPrograms).
precision mediump float;
#include "chunks/city_colour.glsl"
