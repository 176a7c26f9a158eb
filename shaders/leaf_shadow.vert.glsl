#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "leaf_card.glsl"

// Leaves in the shadow pass: cards turned toward the sun, as seen from it; no lighting (and no read
// of the shadow map this pass writes).
layout(location = 0) out vec2 outUv;
layout(location = 1) flat out uint outMesh; // leafShapeCode(): the tree mesh and its leaf shape

void main()
{
    LeafCorner c = leafCorner(frame.sunDirection.xyz, false);
    outUv = c.uv;
    outMesh = leafShapeCode(leafMesh());
    gl_Position = frame.lightViewProj * vec4(c.world, 1.0);
}
