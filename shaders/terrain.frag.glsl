#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;

layout(location = 0) out vec4 outColor;

float hash(vec2 p)
{
    return fract(sin(dot(p, vec2(127.1, 311.7))) * 43758.5453);
}

float noise(vec2 p)
{
    vec2 i = floor(p), f = fract(p);
    vec2 u = f * f * (3.0 - 2.0 * f);
    return mix(mix(hash(i), hash(i + vec2(1, 0)), u.x), mix(hash(i + vec2(0, 1)), hash(i + vec2(1, 1)), u.x), u.y);
}

void main()
{
    vec3 n = normalize(inNormal);
    // Grass and soil patches at two scales.
    float patches = noise(inWorld.xz * 0.08) * 0.6 + noise(inWorld.xz * 0.9) * 0.4;
    vec3 grass = mix(vec3(0.07, 0.12, 0.03), vec3(0.15, 0.19, 0.05), patches);
    vec3 soil = vec3(0.17, 0.13, 0.08);
    vec3 albedo = mix(grass, soil, smoothstep(0.62, 0.8, noise(inWorld.xz * 0.05 + 7.0)));
    vec3 sun = frame.sunDirection.xyz;
    float diffuse = max(dot(n, sun), 0.0) * sunVisibility(inWorld, n);
    vec3 color = albedo * (ambient(n) + frame.sunColor.rgb * diffuse);
    outColor = vec4(toneMap(applyFog(color, inWorld)), 1.0);
}
