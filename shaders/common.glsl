// Shared by Sylva's shaders: the descriptor set, quaternion rotation, lighting, shadows and fog.
// Lavapipe shades on the CPU, where fragment work dominates: what varies slowly over a surface (the
// point in the sun's clip space, the fog) is computed per vertex and interpolated.
#include "interop.h"

// The frame's constants are a storage buffer, not a uniform buffer, and no branch may depend on push
// constants alone: lavapipe (Mesa 22.3) specialises a shader on uniform-buffer and push-constant
// values that decide a branch, compiles the variant again at every bind and never frees it
// (docs/renderer.md, "Shader variants on lavapipe"). Storage-buffer loads are not specialised.
layout(std430, set = 0, binding = kBindingFrame) readonly buffer Frame { FrameUniforms frame; };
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

// Vertex stage: the point in the shadow map's space (uv in xy, biased depth in z; the sun's
// projection is orthographic, so this interpolates exactly), pushed off the surface against acne.
vec3 lightSpace(vec3 worldPos, vec3 normal)
{
    vec4 p = frame.lightViewProj * vec4(worldPos + normal * 0.03, 1.0);
    return vec3(p.xy * 0.5 + 0.5, p.z - frame.shadowParams.y);
}

// Vertex stage: the fog toward a point, rgb its colour (the sky near the horizon that way), a amount.
vec4 fogAt(vec3 worldPos)
{
    vec3 toPoint = worldPos - frame.cameraPosition.xyz;
    float dist = length(toPoint);
    float amount = 1.0 - exp(-frame.skyHorizon.w * dist);
    return vec4(skyColor(normalize(vec3(toPoint.x, 0.05 * dist + 1e-6, toPoint.z))), amount);
}

// Fraction of sunlight reaching a point given by lightSpace(): one bilinear depth-compare tap (a 2x2
// PCF in the sampler). Per fragment on bark and ground (four taps cost the ground 3 ms a frame on
// lavapipe); per corner on leaves, which are about a shadow-map texel large (2048 over at most 300 m).
float sunVisibility(vec3 p)
{
    if (frame.sunDirection.w < 0.5)
        return 1.0;
    if (p.x <= 0.0 || p.y <= 0.0 || p.x >= 1.0 || p.y >= 1.0 || p.z >= 1.0)
        return 1.0;
    return textureLod(shadowMap, p, 0.0);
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

// A shaded colour as written to the target: tone-mapped, then encoded. Its square roots and divisions
// are a large part of a cheap fragment shader on the CPU, so surfaces whose colour varies smoothly
// (ground, sky, leaves, impostors' fog) encode per vertex and interpolate encoded colours.
vec3 displayColor(vec3 c)
{
    return toDisplay(toneMap(c));
}
