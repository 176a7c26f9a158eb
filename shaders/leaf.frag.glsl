#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "leaf_blade.glsl"

// Lit and encoded per corner by leaf.vert.glsl (the blade's and the veins' colours): here only the
// blade's shape, its veins and its rim.
layout(location = 0) in vec4 inUvBlade; // xy uv, zw encoded blade colour rg
layout(location = 1) in vec4 inBladeVein; // x blade b, yzw encoded vein colour
layout(location = 2) flat in uint inMesh;

layout(location = 0) out vec4 outColor;

void main()
{
    float s, ax;
    float distance = leafBladeDistance(inUvBlade.xy, inMesh, s, ax);
    if (distance < 0.0)
        discard;
    vec3 blade = vec3(inUvBlade.zw, inBladeVein.x);
    outColor = vec4(mix(blade, inBladeVein.yzw, leafVeinAmountFor(inMesh, s, ax)) * leafRimShade(distance), 1.0);
}
