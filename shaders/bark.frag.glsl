#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(set = 0, binding = kBindingBarkTexture) uniform sampler2DArray barkTexture;

#define BARK_VARYING in
#include "bark_varyings.glsl"

layout(location = 0) out vec4 outColor;

void main()
{
    vec2 uv = vec2(barkUv.x, barkUv.y * 0.5);
    vec4 texel = texture(barkTexture, vec3(uv, barkLayerIndex));
    vec3 bark = texel.rgb;

    // Normal variation from the bark's relief height, in alpha (screen-space derivative bump mapping,
    // Mikkelsen 2010); glTF export writes the same relief as a normal map.
    vec3 n = normalize(barkNormal);
    float height = texel.a * 0.8;
    vec3 dpdx = dFdx(barkWorld), dpdy = dFdy(barkWorld);
    float dhdx = dFdx(height), dhdy = dFdy(height);
    vec3 r1 = cross(dpdy, n), r2 = cross(n, dpdx);
    float det = dot(dpdx, r1);
    bool suggestion = barkColor.w > 1.5; // plain light blue: no bark texture, no bump
    if (abs(det) > 1e-12 && !suggestion) {
        vec3 grad = sign(det) * (dhdx * r1 + dhdy * r2);
        n = normalize(abs(det) * n - 0.6 * grad);
    }

    vec3 albedo = suggestion ? barkColor.rgb * 0.8 : bark * barkColor.rgb * 1.2;
    vec3 sun = frame.sunDirection.xyz;
    float diffuse = max(dot(n, sun), 0.0) * sunVisibility(barkLight);
    vec3 color = albedo * (ambient(n) + frame.sunColor.rgb * diffuse);
    if (mod(barkColor.w, 2.0) > 0.5)
        color = mix(color, vec3(1.0, 0.75, 0.2), 0.35);
    outColor = vec4(displayColor(mix(color, barkFog.rgb, barkFog.a)), 1.0);
}
