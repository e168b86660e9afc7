#version 460

layout(location = 0) in float lightDepth;
layout(location = 0) out vec4 depth;

void main() { depth = vec4(lightDepth, 0.0, 0.0, 0.0); }
