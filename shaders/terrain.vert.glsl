#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec4 inNormal;
layout(location = 2) in vec2 inUv;

layout(location = 0) out vec3 outWorld;
layout(location = 1) out vec3 outNormal;

void main()
{
    outWorld = inPosition;
    outNormal = normalize(inNormal.xyz);
    gl_Position = frame.viewProj * vec4(inPosition, 1.0);
}
