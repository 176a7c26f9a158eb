#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(set = 0, binding = kBindingLeafTexture) uniform sampler2D leafTexture;

layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inColor;
layout(location = 4) in vec4 inLight;
layout(location = 5) in vec4 inFog;

layout(location = 0) out vec4 outColor;

void main()
{
    vec4 tex = texture(leafTexture, inUv);
    if (tex.a < 0.5)
        discard;
    vec3 n = normalize(inNormal);
    vec3 toEye = normalize(frame.cameraPosition.xyz - inWorld);
    if (dot(n, toEye) < 0.0)
        n = -n;
    vec3 sun = frame.sunDirection.xyz;
    float visibility = sunVisibilityFastAt(inLight);
    // Wrapped diffuse for the side facing the sun, translucency for light coming through the blade.
    float diffuse = max(dot(n, sun) * 0.6 + 0.4, 0.0);
    float translucency = pow(max(dot(-toEye, sun), 0.0), 3.0) * 0.6;
    vec3 albedo = tex.rgb * inColor.rgb;
    vec3 color = albedo * (ambient(n) + frame.sunColor.rgb * (diffuse + translucency) * visibility);
    outColor = vec4(toneMap(mix(color, inFog.rgb, inFog.a)), 1.0);
}
