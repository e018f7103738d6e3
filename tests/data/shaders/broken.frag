#version 300 es
// Deliberately broken: uses an undeclared variable. tests/CMakeLists.txt checks that the
// shader pipeline rejects it with glslangValidator's message.
precision mediump float;
out vec4 o_color;
void main() { o_color = undeclared_color; }
