#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "material.glsl"

// Bark: tree-local vertices of the shared arena, placed by the tree instance (gl_InstanceIndex
// includes the indirect command's firstInstance).
layout(std430, set = 0, binding = kBindingInstances) readonly buffer Instances { TreeInstance instances[]; };
#include "wind.glsl"

// engine::TreeVertex: unorm16 position in the mesh's box (w 1 for a suggestion), octahedral normal
// (snorm16), half-float uv.
layout(location = 0) in vec4 inPosition;
layout(location = 1) in vec2 inNormal;
layout(location = 2) in vec2 inUv;

vec3 octahedralDecode(vec2 e)
{
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    float t = max(-n.z, 0.0);
    n.xy += mix(vec2(t), vec2(-t), greaterThanEqual(n.xy, vec2(0.0)));
    return normalize(n);
}

#define BARK_VARYING out
#include "bark_varyings.glsl"

void main()
{
    TreeInstance inst = instances[gl_InstanceIndex];
    const uint mesh = draw.pass == kPassCapture ? draw.captureMesh : uint(inst.params.y);
    vec3 local = meshInfos[mesh].vertexOrigin.xyz + inPosition.xyz * meshInfos[mesh].vertexExtent.xyz;
    vec3 world = rotateByQuaternion(inst.rotation, local * inst.positionScale.w) + inst.positionScale.xyz;
    vec3 rest = world;
    if (windOn())
        world = windDisplace(windTree(inst), world);
    barkWorld = world;
    barkNormal = rotateByQuaternion(inst.rotation, octahedralDecode(inNormal));
    barkUv = inUv;
    // A vertex whose position has w = 1 belongs to a suggestion (a sketched tree's predicted branch):
    // drawn plain light blue whatever the tree's bark; w + 2 tells the fragment stage.
    barkColor = inPosition.w > 0.5 ? vec4(0.55, 0.78, 1.0, inst.barkColor.w + 2.0) : inst.barkColor;
    barkLight = lightSpace(windShadowPoint(rest, world), barkNormal);
    barkFog = fogAt(world);
    barkLayerIndex = barkLayer(meshLook(mesh));
    mat4 viewProj = draw.pass == kPassShadow ? frame.lightViewProj
                  : draw.pass == kPassCapture ? draw.captureViewProj : frame.viewProj;
    gl_Position = viewProj * vec4(world, 1.0);
}
