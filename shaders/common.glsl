// Shared by Sylva's shaders: the descriptor set, quaternion rotation, lighting, shadows and fog.
// Lavapipe shades on the CPU, where fragment work dominates: what varies slowly over a surface (the
// point in the sun's clip space, the fog) is computed per vertex and interpolated.
#include "interop.h"

layout(set = 0, binding = kBindingFrame) uniform Frame { FrameUniforms frame; };
layout(set = 0, binding = kBindingShadowMap) uniform sampler2DShadow shadowMap;
layout(push_constant) uniform Push { DrawConstants draw; };

vec3 rotateByQuaternion(vec4 q, vec3 v)
{
    vec3 t = 2.0 * cross(q.xyz, v);
    return v + q.w * t + cross(q.xyz, t);
}

vec3 skyColor(vec3 dir)
{
    // sqrt rather than a pow: every transcendental counts on the CPU rasterizer.
    float up = clamp(dir.y, 0.0, 1.0);
    return mix(frame.skyHorizon.rgb, frame.skyZenith.rgb, sqrt(up));
}

// Vertex stage: the point in the sun's clip space, pushed off the surface against acne.
vec4 lightSpace(vec3 worldPos, vec3 normal)
{
    return frame.lightViewProj * vec4(worldPos + normal * 0.03, 1.0);
}

// Vertex stage: the fog toward a point, rgb its colour (the sky near the horizon that way), a amount.
vec4 fogAt(vec3 worldPos)
{
    vec3 toPoint = worldPos - frame.cameraPosition.xyz;
    float dist = length(toPoint);
    float amount = 1.0 - exp(-frame.skyHorizon.w * dist);
    return vec4(skyColor(normalize(vec3(toPoint.x, 0.05 * dist + 1e-6, toPoint.z))), amount);
}

// Fragment stage, whole fragment: the fog at a world point (impostors, which have no per-vertex fog).
vec3 applyFog(vec3 color, vec3 worldPos)
{
    vec4 fog = fogAt(worldPos);
    return mix(color, fog.rgb, fog.a);
}

// Fraction of sunlight reaching a point given in the sun's clip space: four bilinear depth-compare
// taps (each a 2x2 PCF in the sampler), so soft edges cost four samples.
float sunVisibilityAt(vec4 p)
{
    if (frame.sunDirection.w < 0.5)
        return 1.0;
    p.xyz /= p.w;
    vec2 uv = p.xy * 0.5 + 0.5;
    if (uv.x <= 0.0 || uv.y <= 0.0 || uv.x >= 1.0 || uv.y >= 1.0 || p.z >= 1.0)
        return 1.0;
    float texel = frame.shadowParams.x;
    float z = p.z - frame.shadowParams.y;
    return 0.25 * (texture(shadowMap, vec3(uv + vec2(-0.75, -0.75) * texel, z)) +
                   texture(shadowMap, vec3(uv + vec2(0.75, -0.75) * texel, z)) +
                   texture(shadowMap, vec3(uv + vec2(-0.75, 0.75) * texel, z)) +
                   texture(shadowMap, vec3(uv + vec2(0.75, 0.75) * texel, z)));
}

// One bilinear tap: for leaves, whose own cut-outs hide the difference, at a quarter of the cost.
float sunVisibilityFastAt(vec4 p)
{
    if (frame.sunDirection.w < 0.5)
        return 1.0;
    p.xyz /= p.w;
    vec2 uv = p.xy * 0.5 + 0.5;
    if (uv.x <= 0.0 || uv.y <= 0.0 || uv.x >= 1.0 || uv.y >= 1.0 || p.z >= 1.0)
        return 1.0;
    return texture(shadowMap, vec3(uv, p.z - frame.shadowParams.y));
}

// Hemispheric ambient: sky from above, warm ground bounce from below.
vec3 ambient(vec3 n)
{
    vec3 ground = vec3(0.20, 0.18, 0.14);
    return mix(ground, frame.skyZenith.rgb * 0.9 + frame.skyHorizon.rgb * 0.3, n.y * 0.5 + 0.5) * 0.45;
}

// Filmic-ish tone curve that keeps the sun-lit side from clipping.
vec3 toneMap(vec3 c)
{
    return c / (1.0 + c * 0.25);
}
