#include "sky_model.glsl"

// The sky's radiance toward a direction (sky.vert.glsl, sky.frag.glsl): the horizon-to-zenith gradient,
// the sun's glow and, scaled by `disc`, its disc.
vec3 skyRadiance(vec3 dir, float disc)
{
    float sunAmount = max(dot(dir, frame.sunDirection.xyz), 0.0);
    // A glow from products rather than a high power: every transcendental counts on the CPU.
    float glow = sunAmount * sunAmount;
    glow *= glow;
    glow *= glow;
    return skyColor(dir) + frame.sunColor.rgb * (disc * 4.0 + glow * glow * 0.08);
}

// The disc's coverage for a direction's cosine to the sun.
float sunDisc(float sunAmount)
{
    return smoothstep(0.9993, 0.9996, sunAmount);
}
