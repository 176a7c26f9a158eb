#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "sky.glsl"

layout(location = 0) in vec3 inRay;
layout(location = 1) in vec3 inColor; // encoded per vertex, without the sun's disc
layout(location = 0) out vec4 outColor;

void main()
{
    vec3 color = inColor;
    float sunAmount = dot(inRay, frame.sunDirection.xyz) * inversesqrt(dot(inRay, inRay));
    if (sunAmount > 0.999) {
        // Near the sun only: the whole sky per fragment, with its disc.
        vec3 dir = normalize(inRay);
        color = displayColor(skyRadiance(dir, sunDisc(sunAmount)));
    }
    outColor = vec4(color, 1.0);
}
