#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(location = 0) in vec3 inRay;
layout(location = 0) out vec4 outColor;

void main()
{
    vec3 dir = normalize(inRay);
    vec3 color = skyColor(dir);
    float sunAmount = max(dot(dir, frame.sunDirection.xyz), 0.0);
    // A sun disc and a glow around it, from smoothsteps rather than high powers.
    float disc = smoothstep(0.9993, 0.9996, sunAmount);
    float glow = sunAmount * sunAmount;
    glow *= glow;
    glow *= glow;
    color += frame.sunColor.rgb * (disc * 4.0 + glow * glow * 0.08);
    outColor = displayColor(color);
}
