#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// Bark: tree-local vertices of the shared arena, placed by the tree instance (gl_InstanceIndex
// includes the indirect command's firstInstance).
layout(std430, set = 0, binding = kBindingInstances) readonly buffer Instances { TreeInstance instances[]; };

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec4 inNormal;
layout(location = 2) in vec2 inUv;

layout(location = 0) out vec3 outWorld;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec2 outUv;
layout(location = 3) out vec4 outColor;
layout(location = 4) out vec3 outLight;
layout(location = 5) out vec4 outFog;

void main()
{
    TreeInstance inst = instances[gl_InstanceIndex];
    vec3 world = rotateByQuaternion(inst.rotation, inPosition * inst.positionScale.w) + inst.positionScale.xyz;
    outWorld = world;
    outNormal = rotateByQuaternion(inst.rotation, normalize(inNormal.xyz));
    outUv = inUv;
    outColor = inst.barkColor;
    outLight = lightSpace(world, outNormal);
    outFog = fogAt(world);
    mat4 viewProj = draw.pass == kPassShadow ? frame.lightViewProj
                  : draw.pass == kPassCapture ? draw.captureViewProj : frame.viewProj;
    gl_Position = viewProj * vec4(world, 1.0);
}
