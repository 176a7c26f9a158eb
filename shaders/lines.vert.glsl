#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// Overlay lines (growth volumes as wire frusta), world-space positions with a colour each.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec4 inColor;
layout(location = 0) out vec4 outColor;

void main()
{
    outColor = inColor;
    gl_Position = frame.viewProj * vec4(inPosition, 1.0);
}
