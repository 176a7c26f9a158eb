#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec3 inAlbedo;
layout(location = 3) in vec4 inLight;
layout(location = 4) in vec4 inFog;

layout(location = 0) out vec4 outColor;

void main()
{
    vec3 n = normalize(inNormal);
    vec3 albedo = inAlbedo;
    vec3 sun = frame.sunDirection.xyz;
    float diffuse = max(dot(n, sun), 0.0) * sunVisibilityAt(inLight);
    vec3 color = albedo * (ambient(n) + frame.sunColor.rgb * diffuse);
    outColor = displayColor(mix(color, inFog.rgb, inFog.a));
}
