#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// Leaf cards expanded from instances: six vertices per leaf (two triangles), gl_VertexIndex / 6 is
// the leaf (the indirect command's firstVertex points at the tree's first leaf), gl_InstanceIndex the
// tree instance.
layout(std430, set = 0, binding = kBindingInstances) readonly buffer Instances { TreeInstance instances[]; };
layout(std430, set = 0, binding = kBindingLeaves) readonly buffer Leaves { uint leafWords[]; };

layout(location = 0) out vec3 outWorld;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec2 outUv;
layout(location = 3) out vec4 outColor;
layout(location = 4) out vec4 outLight;
layout(location = 5) out vec4 outFog;

const vec2 kCorners[6] = vec2[](vec2(-0.5, 0.0), vec2(0.5, 0.0), vec2(0.5, 1.0),
                                vec2(-0.5, 0.0), vec2(0.5, 1.0), vec2(-0.5, 1.0));

void main()
{
    uint leaf = uint(gl_VertexIndex) / 6u;
    vec2 corner = kCorners[uint(gl_VertexIndex) % 6u];
    uint base = leaf * kLeafWords;
    vec3 position = vec3(uintBitsToFloat(leafWords[base]), uintBitsToFloat(leafWords[base + 1u]),
                         uintBitsToFloat(leafWords[base + 2u]));
    float size = uintBitsToFloat(leafWords[base + 3u]);
    vec4 q = vec4(uintBitsToFloat(leafWords[base + 4u]), uintBitsToFloat(leafWords[base + 5u]),
                  uintBitsToFloat(leafWords[base + 6u]), uintBitsToFloat(leafWords[base + 7u]));
    vec4 color = unpackUnorm4x8(leafWords[base + 8u]);

    TreeInstance inst = instances[gl_InstanceIndex];
    float scale = inst.positionScale.w;
    vec3 world = rotateByQuaternion(inst.rotation, position * scale) + inst.positionScale.xyz;
    vec3 stalk = rotateByQuaternion(inst.rotation, rotateByQuaternion(q, vec3(0, 1, 0)));
    vec3 blade = rotateByQuaternion(inst.rotation, rotateByQuaternion(q, vec3(0, 0, 1)));

    bool shadow = draw.pass == kPassShadow;
    vec3 toEye = shadow ? frame.sunDirection.xyz : normalize(frame.cameraPosition.xyz - world);
    uint mode = uint(frame.cameraRight.w);
    vec3 xAxis, yAxis, normal;
    if (mode == kLeafModeFacing && !shadow) {
        xAxis = frame.cameraRight.xyz;
        yAxis = frame.cameraUp.xyz;
        normal = normalize(mix(blade, toEye, 0.5));
    } else if (mode == kLeafModeCard) {
        yAxis = stalk;
        xAxis = normalize(cross(stalk, blade));
        normal = blade;
    } else {
        yAxis = stalk;
        vec3 side = cross(stalk, toEye);
        xAxis = dot(side, side) > 1e-8 ? normalize(side) : normalize(cross(stalk, blade));
        normal = normalize(mix(blade, toEye, 0.5));
    }
    float s = size * scale * inst.params.x;
    world += (xAxis * corner.x + yAxis * corner.y) * s;

    outWorld = world;
    outNormal = normal;
    outUv = vec2(corner.x + 0.5, 1.0 - corner.y);
    outColor = color;
    outLight = lightSpace(world, normal);
    outFog = fogAt(world);
    mat4 viewProj = shadow ? frame.lightViewProj : draw.pass == kPassCapture ? draw.captureViewProj : frame.viewProj;
    gl_Position = viewProj * vec4(world, 1.0);
}
