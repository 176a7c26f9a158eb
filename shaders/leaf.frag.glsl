#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "leaf_blade.glsl"

// Lit per corner by leaf.vert.glsl: here only the blade's shape and colour, and the tone curve.
layout(location = 0) in vec4 inUvLight;  // xy uv, zw light rg
layout(location = 1) in vec4 inLightFog; // x light b, yzw fog colour times its amount

layout(location = 0) out vec4 outColor;

void main()
{
    float s, ax;
    float distance = leafBladeDistance(inUvLight.xy, s, ax);
    if (distance < 0.0)
        discard;
    vec3 light = vec3(inUvLight.zw, inLightFog.x);
    outColor = displayColor(leafBladeAlbedo(distance, s, ax) * light + inLightFog.yzw);
}
