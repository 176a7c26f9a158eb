#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(set = 0, binding = kBindingBackdrop) uniform sampler2D backdrop;

layout(location = 0) in vec2 inUv;
layout(location = 1) in vec3 inWorld;
layout(location = 0) out vec4 outColor;

void main()
{
    vec4 c = texture(backdrop, inUv);
    outColor = vec4(toDisplay(c.rgb), c.a * draw.captureViewProj[0].w);
}
