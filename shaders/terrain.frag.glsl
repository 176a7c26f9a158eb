#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// Lit and encoded per vertex by terrain.vert.glsl; the shadow is looked up here, where its edges fall.
layout(location = 0) in vec4 inSunlit;
layout(location = 1) in vec4 inShadow;
layout(location = 2) in float inDepth;

layout(location = 0) out vec4 outColor;

void main()
{
    float visibility = sunVisibility(vec3(inSunlit.a, inShadow.a, inDepth));
    outColor = vec4(mix(inShadow.rgb, inSunlit.rgb, visibility), 1.0);
}
