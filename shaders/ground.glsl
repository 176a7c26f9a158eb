// The ground's colour, per terrain vertex (terrain.vert.glsl; the 2 m grid is finer than the patches):
// meadow in the open and forest floor under the crowns, from noise, slope and altitude, turned by the
// season (FrameUniforms::season). `forest` is the canopy's cover over the point and `altitude` its
// height within the terrain's range, both in [0, 1] (tools/grown/render_scene.cpp, uploadTerrain).
#ifndef SYLVA_GROUND_GLSL
#define SYLVA_GROUND_GLSL

float groundHash(vec2 p)
{
    return fract(sin(dot(p, vec2(127.1, 311.7))) * 43758.5453);
}

float groundNoise(vec2 p)
{
    vec2 i = floor(p), f = fract(p);
    vec2 u = f * f * (3.0 - 2.0 * f);
    return mix(mix(groundHash(i), groundHash(i + vec2(1, 0)), u.x),
               mix(groundHash(i + vec2(0, 1)), groundHash(i + vec2(1, 1)), u.x), u.y);
}

vec3 groundAlbedo(vec3 p, vec3 n, float forest, float altitude)
{
    vec2 xz = p.xz;
    float patches = groundNoise(xz * 0.08) * 0.55 + groundNoise(xz * 0.45) * 0.3 + groundNoise(xz * 1.3) * 0.15;
    // Meadow: lush and dark in hollows, drier and yellower up high and in dry patches.
    float dry = clamp(altitude * 0.7 + (groundNoise(xz * 0.03 + 3.0) - 0.5) * 0.8, 0.0, 1.0);
    vec3 lush = mix(vec3(0.06, 0.12, 0.03), vec3(0.12, 0.19, 0.05), patches);
    vec3 meadow = mix(lush, vec3(0.19, 0.19, 0.07), dry * 0.6);
    // Seasons: fresh green in spring, straw in autumn, dormant grey-brown in winter.
    meadow = mix(meadow, meadow * vec3(1.25, 1.35, 0.9), frame.season.x);
    meadow = mix(meadow, vec3(0.20, 0.17, 0.08) * (0.8 + 0.4 * patches), 0.45 * frame.season.y);
    meadow = mix(meadow, vec3(0.12, 0.11, 0.08) * (0.8 + 0.4 * patches), 0.75 * frame.season.w);
    // Forest floor: leaf litter in brown and rust patches with darker humus, more fallen leaves in autumn.
    float litter = groundNoise(xz * 0.7 + 11.0);
    vec3 floorColor = mix(vec3(0.12, 0.08, 0.04), vec3(0.25, 0.16, 0.08), litter);
    floorColor = mix(floorColor, vec3(0.26, 0.14, 0.06), frame.season.y * (1.0 - 0.6 * frame.season.w) *
                                                         smoothstep(0.4, 0.8, litter) * 0.6);
    floorColor *= 1.0 - 0.3 * frame.season.w; // wet, dark litter in winter
    float floorShare = smoothstep(0.1, 0.7, forest + (patches - 0.5) * 0.5);
    vec3 albedo = mix(meadow, floorColor, floorShare);
    // Bare soil where the ground is steep, and in a few patches.
    vec3 soil = vec3(0.17, 0.13, 0.08);
    float bare = max(smoothstep(0.92, 0.8, n.y), smoothstep(0.66, 0.82, groundNoise(xz * 0.05 + 7.0)) * 0.8);
    return mix(albedo, soil, bare);
}

#endif
