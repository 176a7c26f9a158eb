#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "leaf_blade.glsl"

// Leaves in the shadow pass: depth only, cut out to the blade like the shaded leaves.
layout(location = 0) in vec2 inUv;
layout(location = 1) flat in uint inMesh;

void main()
{
    float s, ax;
    if (leafBladeDistance(inUv, inMesh, s, ax) < 0.0)
        discard;
}
