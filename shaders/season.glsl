// Seasons and per-leaf colour (FrameUniforms::season, engine::SeasonState): deciduous leaves are fresh
// and small in spring, turn to their look's autumn colour leaf by leaf, and are shed by a per-leaf hash
// until the tree is bare; evergreens keep theirs, a little darker in winter. Needs material.glsl.
#ifndef SYLVA_SEASON_GLSL
#define SYLVA_SEASON_GLSL

bool meshEvergreen(uint mesh) { return meshInfos[mesh].look.y > 0.5; }

// A leaf's hash from its card's first three words, its position, size and orientation as stored (not
// its index: the arena packing and the level's prefix must not change which leaves fall).
float leafHash(uvec3 b)
{
    return hash01(b.x ^ hashUint(b.y ^ hashUint(b.z + 0x5ea5u)));
}

// Whether the leaf with hash h has been shed: the season's share of a deciduous tree's leaves.
bool leafShed(uint mesh, float h) { return !meshEvergreen(mesh) && h < frame.season.z; }

// The leaf's size factor: spring's young leaves are smaller.
float leafSeasonSize(uint mesh) { return meshEvergreen(mesh) ? 1.0 : 1.0 - 0.3 * frame.season.x; }

// The leaf's colour (linear) from its grown colour: a per-leaf variation in brightness and hue, then the
// season's change.
vec3 leafSeasonColor(vec3 grown, uint mesh, float h)
{
    float h2 = fract(h * 7.31 + 0.17), h3 = fract(h * 13.77 + 0.41);
    vec3 color = grown * (0.82 + 0.36 * h2) * vec3(0.92 + 0.16 * h3, 1.0, 0.95 + 0.1 * h2);
    if (meshEvergreen(mesh)) {
        // New light shoots on some sprays in spring; darker, greyer needles in winter.
        color = mix(color, color * vec3(1.35, 1.4, 1.0) + vec3(0.02, 0.04, 0.0), frame.season.x * step(h3, 0.35));
        return color * (1.0 - 0.25 * frame.season.w);
    }
    color = mix(color, color * vec3(1.2, 1.3, 0.75) + vec3(0.05, 0.07, 0.0), frame.season.x);
    // Autumn: each leaf turns when the season's spread passes its own hash, to the look's colour varied
    // per leaf, and the last leaves brown before they fall.
    float turn = clamp((frame.season.y * 1.3 - 0.7 * h2) * 3.0, 0.0, 1.0);
    vec3 autumn = meshInfos[mesh].autumn.rgb * (0.7 + 0.6 * h3) * vec3(1.0, 0.85 + 0.3 * h, 1.0);
    color = mix(color, autumn, turn);
    float brown = clamp(frame.season.z * 1.4 - h3, 0.0, 1.0) * 0.7;
    return mix(color, vec3(0.22, 0.12, 0.05), brown);
}

#endif
