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
    return 0.25 * (textureLod(shadowMap, vec3(uv + vec2(-0.75, -0.75) * texel, z), 0.0) +
                   textureLod(shadowMap, vec3(uv + vec2(0.75, -0.75) * texel, z), 0.0) +
                   textureLod(shadowMap, vec3(uv + vec2(-0.75, 0.75) * texel, z), 0.0) +
                   textureLod(shadowMap, vec3(uv + vec2(0.75, 0.75) * texel, z), 0.0));
}

// One bilinear tap, usable in the vertex stage: leaves take it per corner, since a leaf is about as
// large as a shadow-map texel (2048 texels over at most 300 m) and their cut-outs hide the rest.
float sunVisibilityFastAt(vec4 p)
{
    if (frame.sunDirection.w < 0.5)
        return 1.0;
    p.xyz /= p.w;
    vec2 uv = p.xy * 0.5 + 0.5;
    if (uv.x <= 0.0 || uv.y <= 0.0 || uv.x >= 1.0 || uv.y >= 1.0 || p.z >= 1.0)
        return 1.0;
    return textureLod(shadowMap, vec3(uv, p.z - frame.shadowParams.y), 0.0);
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

// sRGB encoding, done here: Sylva renders into UNORM targets, since lavapipe's conversion of every
// fragment written to an sRGB target cost about a sixth of a frame. Square roots fitted to the sRGB
// curve: within 1/255 above linear 0.005, 3/255 below.
vec3 toDisplay(vec3 c)
{
    vec3 s1 = sqrt(max(c, vec3(0.0)));
    vec3 s2 = sqrt(s1);
    vec3 s3 = sqrt(s2);
    return 0.585122381 * s1 + 0.783140355 * s2 - 0.368262736 * s3;
}

// Its inverse for display-encoded images (the impostor atlas): a cubic within 0.5/255 of sRGB's.
vec3 fromDisplay(vec3 c)
{
    return c * (c * (c * 0.305306011 + 0.682171111) + 0.012522878);
}

// A shaded colour as written to the target: tone-mapped, then encoded.
vec4 displayColor(vec3 c)
{
    return vec4(toDisplay(toneMap(c)), 1.0);
}
