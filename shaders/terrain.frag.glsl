#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// Lit per vertex by terrain.vert.glsl; the shadow is looked up here, where its edges fall.
layout(location = 0) in vec3 inSky;
layout(location = 1) in vec3 inSun;
layout(location = 2) in vec3 inFog;
layout(location = 3) in vec4 inLight;

layout(location = 0) out vec4 outColor;

void main()
{
    outColor = displayColor(inSky + inSun * sunVisibilityFastAt(inLight) + inFog);
}
