#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// Leaves in the shadow pass: depth only, cut out by the blade's alpha like the shaded leaves.
layout(set = 0, binding = kBindingLeafTexture) uniform sampler2D leafTexture;

layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inColor;

void main()
{
    if (texture(leafTexture, inUv).a < 0.5)
        discard;
}
