#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(set = 0, binding = kBindingImpostors) uniform sampler2D impostorAtlas;

layout(location = 0) in vec2 inUv;
layout(location = 1) in vec4 inFog;
layout(location = 2) in float inLod;
layout(location = 3) flat in float inShade;
layout(location = 0) out vec4 outColor;

void main()
{
    vec4 c = textureLod(impostorAtlas, inUv, inLod);
    if (c.a < 0.5)
        discard;
    // The capture is already lit, tone-mapped and encoded (its mips premultiplied by coverage); only
    // the fog is the viewer's.
    vec3 color = c.rgb / c.a * inShade;
    outColor = vec4(sqrt(color * color * inFog.a + inFog.rgb), 1.0);
}
