#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "ground.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec4 inNormal;
layout(location = 2) in vec2 inUv;

// The ground is lit and encoded per vertex (its grid is finer than its hills), in sunlight and in
// shadow; the fragment stage looks up the sun's visibility and mixes the two.
layout(location = 0) out vec4 outSunlit;  // rgb encoded colour in sunlight, a shadow-map u
layout(location = 1) out vec4 outShadow;  // rgb encoded colour in shadow, a shadow-map v
layout(location = 2) out float outDepth;  // biased depth in the shadow map

void main()
{
    vec3 n = normalize(inNormal.xyz);
    vec3 albedo = groundAlbedo(inPosition, n, inUv.x, inUv.y); // uv: canopy cover, altitude
    vec4 fog = fogAt(inPosition);
    vec3 sky = mix(albedo * ambient(n), fog.rgb, fog.a);
    vec3 sun = albedo * frame.sunColor.rgb * max(dot(n, frame.sunDirection.xyz), 0.0) * (1.0 - fog.a);
    vec3 light = lightSpace(inPosition, n);
    outSunlit = vec4(displayColor(sky + sun), light.x);
    outShadow = vec4(displayColor(sky), light.y);
    outDepth = light.z;
    gl_Position = frame.viewProj * vec4(inPosition, 1.0);
}
