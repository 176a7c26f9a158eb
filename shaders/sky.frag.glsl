#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "sky.glsl"

layout(location = 0) in vec3 inRay;
layout(location = 1) in vec3 inColor; // encoded per vertex, without the sun's disc
layout(location = 2) in vec3 inRadiance; // linear, per vertex: the sky model's (unused without it)
layout(location = 0) out vec4 outColor;

void main()
{
    vec3 color = inColor;
    float sunAmount = dot(inRay, frame.sunDirection.xyz) * inversesqrt(dot(inRay, inRay));
    if (sunAmount > 0.999) {
        // Near the sun only: the whole sky per fragment, with its disc.
        vec3 dir = normalize(inRay);
        // The sky model is evaluated per vertex only (its exponentials per fragment cost the whole sky on
        // lavapipe, which runs both sides of a branch): its interpolated radiance plus the disc.
        float disc = sunDisc(sunAmount);
        vec3 radiance = skyModelOn() ? inRadiance + frame.sunColor.rgb * (disc * 4.0) : skyRadiance(dir, disc);
        color = displayColor(radiance);
    }
    outColor = vec4(color, 1.0);
}
