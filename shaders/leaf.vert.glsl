#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "leaf_card.glsl"

// Leaves in the main and capture passes. A leaf is a few centimetres across, a few pixels on screen,
// about a shadow-map texel: it is lit per corner (sun, shadow, translucency, fog) and its two colours
// (blade and vein) encoded there; the fragment stage draws the blade and mixes them.
layout(location = 0) out vec4 outUvBlade;  // xy uv, zw encoded blade colour rg
layout(location = 1) out vec4 outBladeVein; // x blade b, yzw encoded vein colour
layout(location = 2) flat out uint outMesh; // the tree mesh (its drawn blade, if any)

void main()
{
    LeafCorner c = leafCorner(vec3(0), true);
    vec3 eye = normalize(frame.cameraPosition.xyz - c.world);
    vec3 n = dot(c.normal, eye) < 0.0 ? -c.normal : c.normal;
    vec3 sun = frame.sunDirection.xyz;
    float visibility = sunVisibility(lightSpace(windShadowPoint(c.rest, c.world), n));
    // Wrapped diffuse for the side facing the sun, translucency for light coming through the blade.
    float diffuse = max(dot(n, sun) * 0.6 + 0.4, 0.0);
    float through = max(dot(-eye, sun), 0.0);
    float translucency = through * through * through * 0.6;
    vec4 fog = fogAt(c.world);
    vec3 light = c.color.rgb * (ambient(n) + frame.sunColor.rgb * (diffuse + translucency) * visibility) * (1.0 - fog.a);
    vec3 blade = displayColor(kBladeAlbedo * light + fog.rgb * fog.a);
    // The veins' colour as the blade's times the ratio of their encoded albedos (encoding is near a
    // power law): a second encoding per corner cost a tenth of the leaves' vertex work.
    vec3 vein = min(blade * kVeinOverBlade, vec3(1.0));
    outUvBlade = vec4(c.uv, blade.rg);
    outBladeVein = vec4(blade.b, vein);
    outMesh = leafMesh();
    mat4 viewProj = draw.pass == kPassCapture ? draw.captureViewProj : frame.viewProj;
    gl_Position = viewProj * vec4(c.world, 1.0);
}
