// Shared by Sylva's shaders: the descriptor set, quaternion rotation, lighting, shadows and fog.
#include "interop.h"

layout(set = 0, binding = kBindingFrame) uniform Frame { FrameUniforms frame; };
layout(set = 0, binding = kBindingShadowMap) uniform sampler2DShadow shadowMap;
layout(push_constant) uniform Push { DrawConstants draw; };

vec3 rotateByQuaternion(vec4 q, vec3 v)
{
    vec3 t = 2.0 * cross(q.xyz, v);
    return v + q.w * t + cross(q.xyz, t);
}

// Fraction of sunlight reaching a world point: four bilinear depth-compare taps (each a 2x2 PCF in
// the sampler), so soft edges cost four samples. Fragment work dominates on lavapipe.
float sunVisibility(vec3 worldPos, vec3 normal)
{
    if (frame.sunDirection.w < 0.5)
        return 1.0;
    vec4 p = frame.lightViewProj * vec4(worldPos + normal * 0.03, 1.0);
    p.xyz /= p.w;
    vec2 uv = p.xy * 0.5 + 0.5;
    if (uv.x <= 0.0 || uv.y <= 0.0 || uv.x >= 1.0 || uv.y >= 1.0 || p.z >= 1.0)
        return 1.0;
    float texel = frame.shadowParams.x;
    float z = p.z - frame.shadowParams.y;
    float sum = texture(shadowMap, vec3(uv + vec2(-0.75, -0.75) * texel, z)) +
                texture(shadowMap, vec3(uv + vec2(0.75, -0.75) * texel, z)) +
                texture(shadowMap, vec3(uv + vec2(-0.75, 0.75) * texel, z)) +
                texture(shadowMap, vec3(uv + vec2(0.75, 0.75) * texel, z));
    return sum * 0.25;
}

// One bilinear tap: for leaves, whose own cut-outs hide the difference, at a quarter of the cost.
float sunVisibilityFast(vec3 worldPos, vec3 normal)
{
    if (frame.sunDirection.w < 0.5)
        return 1.0;
    vec4 p = frame.lightViewProj * vec4(worldPos + normal * 0.03, 1.0);
    p.xyz /= p.w;
    vec2 uv = p.xy * 0.5 + 0.5;
    if (uv.x <= 0.0 || uv.y <= 0.0 || uv.x >= 1.0 || uv.y >= 1.0 || p.z >= 1.0)
        return 1.0;
    return texture(shadowMap, vec3(uv, p.z - frame.shadowParams.y));
}

vec3 skyColor(vec3 dir)
{
    // sqrt instead of pow: lavapipe shades on the CPU, where every transcendental counts.
    float up = clamp(dir.y, 0.0, 1.0);
    return mix(frame.skyHorizon.rgb, frame.skyZenith.rgb, sqrt(up));
}

// Hemispheric ambient: sky from above, warm ground bounce from below.
vec3 ambient(vec3 n)
{
    vec3 ground = vec3(0.20, 0.18, 0.14);
    return mix(ground, frame.skyZenith.rgb * 0.9 + frame.skyHorizon.rgb * 0.3, n.y * 0.5 + 0.5) * 0.45;
}

vec3 applyFog(vec3 color, vec3 worldPos)
{
    vec3 toPoint = worldPos - frame.cameraPosition.xyz;
    float dist = length(toPoint);
    float fog = 1.0 - exp(-frame.skyHorizon.w * dist);
    return mix(color, skyColor(normalize(vec3(toPoint.x, 0.05 * dist, toPoint.z))), fog);
}

// Filmic-ish tone curve that keeps the sun-lit side from clipping.
vec3 toneMap(vec3 c)
{
    return c / (1.0 + c * 0.25);
}
