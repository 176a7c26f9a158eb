#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "material.glsl"

// Bark: tree-local vertices of the shared arena, placed by the tree instance (gl_InstanceIndex
// includes the indirect command's firstInstance).
layout(std430, set = 0, binding = kBindingInstances) readonly buffer Instances { TreeInstance instances[]; };
#include "wind.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec4 inNormal;
layout(location = 2) in vec2 inUv;

#define BARK_VARYING out
#include "bark_varyings.glsl"

void main()
{
    TreeInstance inst = instances[gl_InstanceIndex];
    vec3 world = rotateByQuaternion(inst.rotation, inPosition * inst.positionScale.w) + inst.positionScale.xyz;
    vec3 rest = world;
    if (windOn())
        world = windDisplace(windTree(inst), world);
    barkWorld = world;
    barkNormal = rotateByQuaternion(inst.rotation, normalize(inNormal.xyz));
    barkUv = inUv;
    // A vertex whose normal has w > 0 belongs to a suggestion (a sketched tree's predicted branch):
    // drawn plain light blue whatever the tree's bark; w + 2 tells the fragment stage.
    barkColor = inNormal.w > 0.5 ? vec4(0.55, 0.78, 1.0, inst.barkColor.w + 2.0) : inst.barkColor;
    barkLight = lightSpace(windShadowPoint(rest, world), barkNormal);
    barkFog = fogAt(world);
    barkLayerIndex = barkLayer(meshLook(draw.pass == kPassCapture ? draw.captureMesh : uint(inst.params.y)));
    mat4 viewProj = draw.pass == kPassShadow ? frame.lightViewProj
                  : draw.pass == kPassCapture ? draw.captureViewProj : frame.viewProj;
    gl_Position = viewProj * vec4(world, 1.0);
}
