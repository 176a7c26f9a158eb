#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// A full-screen triangle at the far plane; the view ray is computed per vertex (it is linear in
// screen space), so the fragment shader does no matrix work.
layout(location = 0) out vec3 outRay;

void main()
{
    vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2) * 2.0 - 1.0;
    vec4 far = frame.inverseViewProj * vec4(p, 1.0, 1.0);
    outRay = far.xyz / far.w - frame.cameraPosition.xyz;
    gl_Position = vec4(p, 1.0, 1.0);
}
