#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// The reference photo: a quad whose world corners (bottom-left, bottom-right, top-right, top-left)
// arrive in the push constants.
layout(location = 0) out vec2 outUv;
layout(location = 1) out vec3 outWorld;

const int kCorner[6] = int[](0, 1, 2, 0, 2, 3);
const vec2 kUv[4] = vec2[](vec2(0, 1), vec2(1, 1), vec2(1, 0), vec2(0, 0));

void main()
{
    int c = kCorner[gl_VertexIndex % 6];
    vec3 world = draw.captureViewProj[c].xyz;
    outUv = kUv[c];
    outWorld = world;
    gl_Position = frame.viewProj * vec4(world, 1.0);
}
