#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec4 inNormal;
layout(location = 2) in vec2 inUv;

// The ground is lit and encoded per vertex (its grid is finer than its hills), in sunlight and in
// shadow; the fragment stage looks up the sun's visibility and mixes the two.
layout(location = 0) out vec4 outSunlit;  // rgb encoded colour in sunlight, a shadow-map u
layout(location = 1) out vec4 outShadow;  // rgb encoded colour in shadow, a shadow-map v
layout(location = 2) out float outDepth;  // biased depth in the shadow map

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
    // Grass and soil patches at two scales, per vertex (the grid is finer than the patches).
    float patches = noise(inPosition.xz * 0.08) * 0.6 + noise(inPosition.xz * 0.45) * 0.4;
    vec3 grass = mix(vec3(0.07, 0.12, 0.03), vec3(0.15, 0.19, 0.05), patches);
    vec3 soil = vec3(0.17, 0.13, 0.08);
    vec3 albedo = mix(grass, soil, smoothstep(0.62, 0.8, noise(inPosition.xz * 0.05 + 7.0)));
    vec3 n = normalize(inNormal.xyz);
    vec4 fog = fogAt(inPosition);
    vec3 sky = mix(albedo * ambient(n), fog.rgb, fog.a);
    vec3 sun = albedo * frame.sunColor.rgb * max(dot(n, frame.sunDirection.xyz), 0.0) * (1.0 - fog.a);
    vec3 light = lightSpace(inPosition, n);
    outSunlit = vec4(displayColor(sky + sun), light.x);
    outShadow = vec4(displayColor(sky), light.y);
    outDepth = light.z;
    gl_Position = frame.viewProj * vec4(inPosition, 1.0);
}
