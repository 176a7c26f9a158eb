#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(location = 0) in vec2 inNdc;
layout(location = 0) out vec4 outColor;

void main()
{
    vec4 far = frame.inverseViewProj * vec4(inNdc, 1.0, 1.0);
    vec4 near = frame.inverseViewProj * vec4(inNdc, 0.0, 1.0);
    vec3 dir = normalize(far.xyz / far.w - near.xyz / near.w);
    vec3 color = skyColor(dir);
    float sunAmount = max(dot(dir, frame.sunDirection.xyz), 0.0);
    color += frame.sunColor.rgb * (pow(sunAmount, 900.0) * 4.0 + pow(sunAmount, 12.0) * 0.08);
    outColor = vec4(toneMap(color), 1.0);
}
