#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// A full-screen triangle at the far plane.
layout(location = 0) out vec2 outNdc;

void main()
{
    vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2) * 2.0 - 1.0;
    outNdc = p;
    gl_Position = vec4(p, 1.0, 1.0);
}
