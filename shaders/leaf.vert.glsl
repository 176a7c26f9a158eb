#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "leaf_card.glsl"

// Leaves in the main and capture passes. A leaf is a few centimetres across, a few pixels on screen,
// about a shadow-map texel: it is lit per corner (sun, shadow, translucency, fog) and its two colours
// (blade and vein) encoded there; the fragment stage draws the blade and mixes them.
layout(location = 0) out vec4 outUvBlade;  // xy uv, zw encoded blade colour rg
layout(location = 1) out vec4 outBladeVein; // x blade b, yzw encoded vein colour
layout(location = 2) flat out uint outMesh; // leafShapeCode(): the tree mesh and its leaf shape

// Crown self-occlusion: a leaf deep inside its crown (near the middle of the mesh's bounds, whose upper
// part holds the crown) and low in it sees less sky; 1 on the crown's hull.
float crownOcclusion(uint mesh, vec3 local)
{
    vec3 lo = meshInfos[mesh].boundsMin.xyz, hi = meshInfos[mesh].boundsMax.xyz;
    vec3 centre = vec3(0.5 * (lo.x + hi.x), mix(lo.y, hi.y, 0.62), 0.5 * (lo.z + hi.z));
    vec3 halfSize = max(vec3(0.5 * (hi.x - lo.x), 0.4 * (hi.y - lo.y), 0.5 * (hi.z - lo.z)), vec3(1e-3));
    vec3 d = (local - centre) / halfSize;
    float depth = smoothstep(0.15, 1.0, length(d));
    return mix(0.35, 1.0, depth) * mix(0.8, 1.0, clamp(d.y * 0.5 + 0.5, 0.0, 1.0));
}

void main()
{
    LeafCorner c = leafCorner(vec3(0), true);
    vec3 eye = normalize(frame.cameraPosition.xyz - c.world);
    vec3 n = dot(c.normal, eye) < 0.0 ? -c.normal : c.normal;
    vec3 sun = frame.sunDirection.xyz;
    float visibility = sunVisibility(lightSpace(windShadowPoint(c.rest, c.world), n));
    // Wrapped diffuse for the side facing the sun; translucency, yellow-green, for light coming through
    // the blade: looking toward the sun, or the sun behind the blade.
    float diffuse = max(dot(n, sun) * 0.6 + 0.4, 0.0);
    float through = max(dot(-eye, sun), 0.0);
    float translucency = through * through * through * 0.7 + 0.3 * max(-dot(n, sun), 0.0);
    vec4 fog = fogAt(c.world);
    vec3 color = leafSeasonColor(c.color.rgb, c.mesh, c.hash);
    float ao = crownOcclusion(c.mesh, c.local);
    vec3 light = color * (ambient(n) * ao + frame.sunColor.rgb * visibility * mix(0.55, 1.0, ao) *
                          (diffuse + translucency * vec3(1.05, 1.1, 0.6))) * (1.0 - fog.a);
    vec3 blade = displayColor(kBladeAlbedo * light + fog.rgb * fog.a);
    // The veins' colour as the blade's times the ratio of their encoded albedos (encoding is near a
    // power law): a second encoding per corner cost a tenth of the leaves' vertex work.
    vec3 vein = min(blade * kVeinOverBlade, vec3(1.0));
    outUvBlade = vec4(c.uv, blade.rg);
    outBladeVein = vec4(blade.b, vein);
    outMesh = leafShapeCode(c.mesh);
    mat4 viewProj = draw.pass == kPassCapture ? draw.captureViewProj : frame.viewProj;
    gl_Position = viewProj * vec4(c.world, 1.0);
}
