#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// Far trees as impostors: one card per tree, turned about the vertical toward the camera, showing the
// tree's cell of the impostor atlas (a capture of its reduced mesh, lit by the sun).
layout(std430, set = 0, binding = kBindingInstances) readonly buffer Instances { TreeInstance instances[]; };
layout(std430, set = 0, binding = kBindingMeshes) readonly buffer Meshes { MeshInfo meshes[]; };
#define SYLVA_MESHES
#include "wind.glsl"

layout(location = 0) out vec2 outUv;
// The fog per corner (a far tree's card spans little of its range). The atlas holds encoded colours;
// they are mixed with the fog in a gamma-2 space (square, mix, square root), near enough to sRGB's
// for a mix and exact at both ends: rgb the encoded fog colour squared times the amount, a 1 - amount.
layout(location = 1) out vec4 outFog;
layout(location = 2) out float outLod;     // the atlas mip whose cell is about as tall as the card
// Ground cover's share of the captured light in the sun's shadow there (encoded: a factor on the
// encoded colour); exactly 1 for trees, whose far shadows are in their own capture.
layout(location = 3) flat out float outShade;

const vec2 kCorners[6] = vec2[](vec2(0, 0), vec2(1, 0), vec2(1, 1), vec2(0, 0), vec2(1, 1), vec2(0, 1));

void main()
{
    TreeInstance inst = instances[gl_InstanceIndex];
    MeshInfo mesh = meshes[uint(inst.params.y)];
    vec2 corner = kCorners[gl_VertexIndex % 6];
    float scale = inst.positionScale.w;
    vec3 lo = mesh.boundsMin.xyz, hi = mesh.boundsMax.xyz;
    float halfWidth = 0.5 * max(hi.x - lo.x, hi.z - lo.z) * scale;
    vec3 centre = rotateByQuaternion(inst.rotation, vec3(0.5 * (lo.x + hi.x), lo.y, 0.5 * (lo.z + hi.z)) * scale) +
                  inst.positionScale.xyz;
    vec3 toEye = frame.cameraPosition.xyz - centre;
    vec3 right = normalize(cross(vec3(0, 1, 0), vec3(toEye.x, 0, toEye.z) + vec3(1e-5, 0, 0)));
    vec3 world = centre + right * ((corner.x - 0.5) * 2.0 * halfWidth) + vec3(0, corner.y * (hi.y - lo.y) * scale, 0);
    if (windOn())
        world = windBend(windTree(inst), world); // the card leans with the trunk (wind.glsl)

    float cell = mesh.boundsMin.w;
    float perRow = frame.atlasParams.x, rows = frame.atlasParams.y;
    vec2 cellOrigin = vec2(mod(cell, perRow), floor(cell / perRow));
    outUv = (cellOrigin + vec2(corner.x, 1.0 - corner.y)) / vec2(perRow, rows);
    // The card's height on screen, from its base and top (the same for all its corners).
    vec4 base = frame.viewProj * vec4(centre, 1.0);
    vec4 top = frame.viewProj * vec4(centre + vec3(0, (hi.y - lo.y) * scale, 0), 1.0);
    float pixels = abs(top.y / top.w - base.y / base.w) * 0.5 * frame.atlasParams.w;
    outLod = max(log2(frame.atlasParams.z / max(pixels, 1.0)), 0.0);
    outShade = 1.0;
    if (inst.params.z > 0.5) {
        // One tap at the tuft's middle: a tuft is a shadow-map texel or two. In shadow only the sky's
        // light is left, about a third of the capture's sun and sky.
        float visibility = sunVisibility(lightSpace(centre + vec3(0, 0.5 * (hi.y - lo.y) * scale, 0), vec3(0, 1, 0)));
        outShade = sqrt(mix(0.3, 1.0, visibility));
    }
    vec4 fog = fogAt(world);
    vec3 encoded = toDisplay(fog.rgb);
    outFog = vec4(encoded * encoded * fog.a, 1.0 - fog.a);
    gl_Position = frame.viewProj * vec4(world, 1.0);
}
