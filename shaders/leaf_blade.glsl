// Fragment stage. The leaf blade, drawn from its shape rather than sampled: the design of makeLeafTexture
// (engine/textures/texture_gen.cpp, which glTF export still writes as a texture) in a few ALU
// operations. On lavapipe a trilinear sRGB texture fetch per fragment cost more than all the rest
// of a leaf's shading, for fragments that were mostly discarded.
// uv: x across the card (0..1), y down it (0 at the tip's end, 1 at the stalk's).

// A tree mesh's drawn blade (a sketched tree's leaf shape, docs/sketch-model.md "Leaf shape"): its
// MeshInfo's boundsMax.w is 1 and leafBlade holds kLeafBladeStations half-widths, station i at
// (i + 0.5) / kLeafBladeStations along the blade.
#include "material.glsl"

const float kBladeBase = 0.12, kBladeTip = 0.97;

// The drawn blade's half-width at s (0 at the blade's base, 1 at its tip): linear between stations,
// down to 0 at both ends; -1 outside the blade.
float drawnHalfWidth(uint mesh, float s)
{
    if (!(s > 0.0 && s < 1.0))
        return -1.0;
    float x = s * float(kLeafBladeStations) - 0.5;
    int i = int(floor(x));
    float f = x - float(i);
    float w0 = i < 0 ? 0.0 : meshInfos[mesh].leafBlade[i / 4][i % 4];
    int j = i + 1;
    float w1 = j >= int(kLeafBladeStations) ? 0.0 : meshInfos[mesh].leafBlade[j / 4][j % 4];
    // The half stations at the ends run to 0 at s = 0 and s = 1.
    if (i < 0)
        return w1 * (2.0 * f - 1.0);
    if (j >= int(kLeafBladeStations))
        return w0 * (1.0 - 2.0 * f);
    return mix(w0, w1, f);
}

// The blade's half-width at s in (0, 1) per look: broad with rounded lobes (broadleaf), ovate with a
// pointed tip and double teeth (birch), deltoid with a broad base and fine teeth (poplar); the
// texture's 0.4 sin(pi s^0.8)(1 - s/4), as a cubic (within 0.013), is the base of the broadleaf's.
float lookHalfWidth(uint look, float s)
{
    if (look == kLookBirch) {
        float w = 1.9 * s * (1.0 - s) * sqrt(1.0 - s);
        return w * (1.0 - 0.06 * abs(2.0 * fract(s * 12.0) - 1.0) - 0.03 * abs(2.0 * fract(s * 24.0) - 1.0));
    }
    if (look == kLookPoplar) {
        float w = 2.4 * s * (1.0 - s) * (1.0 - s);
        return w * (1.0 - 0.04 * abs(2.0 * fract(s * 16.0) - 1.0));
    }
    float w = 2.18 * s * (1.0 - s) * (1.0 - 0.73 * s);
    float f = fract(s * 4.5);
    return w * (0.68 + 1.28 * f * (1.0 - f)); // lobes (parabolic arches) between sinuses
}

// A conifer's card is a spray: a twig along the midline with needles slanting toward its tip, inside a
// tapering outline. Needles keep at least about a pixel's width (fwidth), so a far spray fills in
// rather than shimmering away. Positive inside, in card units.
float needleSprayDistance(float s, float ax)
{
    float phase = s * 14.0 - ax * 10.0;
    // Before any branch: derivatives need the whole quad. Needles under about a pixel's spacing merge
    // into a solid spray (no thin gaps that would read as a leaf's veins).
    float halfWidth = max(0.12, 0.8 * fwidth(phase));
    float twig = s > -0.1 && s < 1.0 ? 0.012 - ax : -1.0;
    if (!(s > 0.0 && s < 1.0))
        return twig;
    float line = abs(fract(phase) - 0.5);
    // A bottlebrush: needles of about the same length along the twig, shorter at both ends; the edge is
    // their tips, each a little longer or shorter.
    float outline = 0.28 * min(s * 5.0, 1.0) * (1.0 - s * s * s) * (0.85 + 0.3 * line) - ax;
    const float kPhasePerCard = 19.3; // |grad phase| in card units: hypot(14 / 0.85, 10)
    return max(twig, min(outline, (halfWidth - line) * (1.0 / kPhasePerCard)));
}

// Signed distance across the card to the blade's (or the stalk's) edge, positive inside; s the
// fraction along the blade, ax the distance from the midrib. `mesh` the leaf's tree mesh.
float leafBladeDistance(vec2 uv, uint code, out float s, out float ax)
{
    ax = abs(uv.x - 0.5);
    float t = 1.0 - uv.y;
    s = (t - kBladeBase) * (1.0 / (kBladeTip - kBladeBase));
    float halfWidth;
    uint look = code >> 24;
    if (look == kShapeDrawn) {
        halfWidth = drawnHalfWidth(code & 0xffffffu, s);
    } else if (look == kLookConifer) {
        return needleSprayDistance(s, ax);
    } else {
        halfWidth = s > 0.0 && s < 1.0 ? lookHalfWidth(look, s) : -1.0;
    }
    float stalk = t < kBladeBase + 0.03 ? 0.012 + 0.006 * clamp(t / kBladeBase, 0.0, 1.0) - ax : -1.0;
    return max(halfWidth - ax, stalk);
}

// How much of a fragment is vein: the midrib and the lateral veins, faded out where a vein is thinner
// than a pixel (as the texture's mipmaps did).
float leafVeinAmount(float s, float ax)
{
    float phase = s * 9.0 - ax * 7.0;
    float line = abs(phase - round(phase));
    float footprint = fwidth(phase) + 1e-4;           // phase units per pixel
    const float kVeinHalfWidth = 0.044;                // in phase units (0.0035 of the card)
    float lateral = clamp((kVeinHalfWidth - line) / footprint + 0.5, 0.0, 1.0) *
                    min(1.0, 2.0 * kVeinHalfWidth / footprint) * sqrt(clamp(1.0 - ax * 2.5, 0.0, 1.0));
    float midribHalfWidth = 0.010 * (1.0 - 0.6 * clamp(s, 0.0, 1.0));
    float across = fwidth(ax) + 1e-4;
    float midrib = clamp((midribHalfWidth - ax) / across + 0.5, 0.0, 1.0) * min(1.0, 2.0 * midribHalfWidth / across);
    return s <= 0.0 ? 1.0 : max(lateral, midrib);
}

// leafVeinAmount() for a look: a conifer's spray has no veins (its twig is drawn as the blade is).
float leafVeinAmountFor(uint code, float s, float ax)
{
    return (code >> 24) == kLookConifer ? 0.0 : leafVeinAmount(s, ax);
}

// The blade darkens toward its rim; a factor on encoded colour, as the texture's design applied it.
float leafRimShade(float distance)
{
    return 0.88 + 0.12 * clamp(distance * 33.0, 0.0, 1.0);
}
