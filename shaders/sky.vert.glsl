#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "sky.glsl"

// The sky as a screen-covering grid at the far plane (kSkyColumns x kSkyRows cells, six vertices a
// cell), coloured and encoded per vertex: its gradient and the sun's glow are smooth, and a full-screen
// fragment shader's square roots cost several milliseconds on lavapipe. The fragment stage adds the
// sun's disc, the one sharp thing.
layout(location = 0) out vec3 outRay;
layout(location = 1) out vec3 outColor; // encoded
layout(location = 2) out vec3 outRadiance; // linear, for the sun's disc over the sky model

const uvec2 kCellCorners[6] = uvec2[](uvec2(0, 0), uvec2(1, 0), uvec2(1, 1), uvec2(0, 0), uvec2(1, 1), uvec2(0, 1));

void main()
{
    uint cell = uint(gl_VertexIndex) / 6u;
    uvec2 corner = uvec2(cell % kSkyColumns, cell / kSkyColumns) + kCellCorners[uint(gl_VertexIndex) % 6u];
    vec2 p = vec2(corner) / vec2(kSkyColumns, kSkyRows) * 2.0 - 1.0;
    vec4 far = frame.inverseViewProj * vec4(p, 1.0, 1.0);
    outRay = far.xyz / far.w - frame.cameraPosition.xyz;
    // The scene's sky (sky_model.glsl) when it has one: the Preetham sky, which holds its own glow.
    vec3 radiance = skyModelOn() ? skyModelRadiance(normalize(outRay)) : skyRadiance(normalize(outRay), 0.0);
    outRadiance = radiance;
    outColor = displayColor(radiance);
    gl_Position = vec4(p, 1.0, 1.0);
}
