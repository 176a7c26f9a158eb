#include "texture_gen.h"

#include <glm/geometric.hpp>
#include <stb_image_write.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace engine {
namespace {

// splitmix64's finalizer: a well-mixed 64-bit hash of a lattice point, the same on every platform.
uint64_t mix(uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

float lattice(int64_t x, int64_t y, uint64_t salt)
{
    uint64_t h = mix(uint64_t(x) * 0x9e3779b97f4a7c15ull ^ mix(uint64_t(y) + salt));
    return float(h >> 40) * (1.0f / 16777216.0f); // [0, 1)
}

int64_t wrap(int64_t i, int64_t period) { return ((i % period) + period) % period; }

float fade(float t) { return t * t * (3 - 2 * t); }

// Value noise in [0, 1) over a lattice that repeats every (px, py) cells, so a texture sampled over
// exactly one period in each direction tiles.
float periodicNoise(float x, float y, int px, int py, uint64_t salt)
{
    float fx = std::floor(x), fy = std::floor(y);
    int64_t ix = int64_t(fx), iy = int64_t(fy);
    float tx = fade(x - fx), ty = fade(y - fy);
    int64_t x0 = wrap(ix, px), x1 = wrap(ix + 1, px), y0 = wrap(iy, py), y1 = wrap(iy + 1, py);
    float a = lattice(x0, y0, salt), b = lattice(x1, y0, salt);
    float c = lattice(x0, y1, salt), d = lattice(x1, y1, salt);
    float top = a + (b - a) * tx, bottom = c + (d - c) * tx;
    return top + (bottom - top) * ty;
}

// Four octaves of periodicNoise; (u, v) in [0, 1) covers one period of (px, py) base cells.
float periodicFbm(float u, float v, int px, int py, uint64_t salt)
{
    float sum = 0, amplitude = 0.5f, norm = 0;
    for (int octave = 0; octave < 4; ++octave) {
        int scale = 1 << octave;
        sum += amplitude * periodicNoise(u * float(px * scale), v * float(py * scale), px * scale, py * scale,
                                         salt + uint64_t(octave));
        norm += amplitude;
        amplitude *= 0.5f;
    }
    return sum / norm;
}

float clamp01(float x) { return std::clamp(x, 0.0f, 1.0f); }

float smoothstep(float e0, float e1, float x) { return fade(clamp01((x - e0) / (e1 - e0))); }

uint8_t toByte(float x) { return uint8_t(std::lround(clamp01(x) * 255.0f)); }

constexpr uint64_t kLeafSalt = 0x1eaf7e47;
constexpr uint64_t kBarkSalt = 0xba4c7e47;

} // namespace

namespace {

// The drawn blade's half-width at s in (0, 1): linear between stations (i + 0.5) / n, down to 0 at
// both ends (shaders/leaf_blade.glsl's drawnHalfWidth).
float drawnHalfWidth(std::span<const float> blade, float s)
{
    const int n = int(blade.size());
    const float x = s * float(n) - 0.5f;
    const int i = int(std::floor(x));
    const float f = x - float(i);
    if (i < 0)
        return blade[0] * (2.0f * f - 1.0f);
    if (i + 1 >= n)
        return blade[size_t(n - 1)] * (1.0f - 2.0f * f);
    return blade[size_t(i)] + (blade[size_t(i + 1)] - blade[size_t(i)]) * f;
}

} // namespace

namespace {

// shaders/leaf_blade.glsl's lookHalfWidth: the blade's half-width at s in (0, 1) per look.
float lookHalfWidth(TreeLook look, float s)
{
    auto tooth = [](float x) { return std::abs(2.0f * (x - std::floor(x)) - 1.0f); };
    if (look == TreeLook::Birch)
        return 1.9f * s * (1 - s) * std::sqrt(1 - s) * (1 - 0.06f * tooth(s * 12) - 0.03f * tooth(s * 24));
    if (look == TreeLook::Poplar)
        return 2.4f * s * (1 - s) * (1 - s) * (1 - 0.04f * tooth(s * 16));
    const float w = 2.18f * s * (1 - s) * (1 - 0.73f * s);
    const float f = s * 4.5f - std::floor(s * 4.5f);
    return w * (0.68f + 1.28f * f * (1 - f));
}

// shaders/leaf_blade.glsl's needleSprayDistance at a needle width of a texel or more.
float needleSprayDistance(float s, float ax, float pixel)
{
    const float twig = s > -0.1f && s < 1.0f ? 0.012f - ax : -1.0f;
    if (!(s > 0 && s < 1))
        return twig;
    const float phase = s * 14 - ax * 10;
    const float line = std::abs(phase - std::floor(phase) - 0.5f);
    const float halfWidth = std::max(0.12f, 0.8f * 19.3f * pixel);
    const float outline = 0.28f * std::min(s * 5.0f, 1.0f) * (1 - s * s * s) * (0.85f + 0.3f * line) - ax;
    return std::max(twig, std::min(outline, (halfWidth - line) / 19.3f));
}

} // namespace

Image makeLeafTexture(int size, std::span<const float> blade, TreeLook look)
{
    const bool drawn = blade.size() == kLeafBladeStations;
    assert(size >= 16 && size <= 4096);
    Image image{size, size, std::vector<uint8_t>(size_t(size) * size * 4)};
    const float pixel = 1.0f / float(size);
    // The blade runs from kBase to kTip along the card (fractions of its height); the stalk below it.
    constexpr float kBase = 0.12f, kTip = 0.97f, kHalfWidth = 0.40f;
    constexpr float kPi = std::numbers::pi_v<float>;
    // Lateral veins: lines of constant phase = s * kVeinsAlong - |x| * kVeinsSlant (s along the blade).
    constexpr float kVeinsAlong = 9.0f, kVeinsSlant = 7.0f;
    const float veinGradient = std::hypot(kVeinsAlong / (kTip - kBase), kVeinsSlant);

    for (int row = 0; row < size; ++row) {
        const float t = 1.0f - (float(row) + 0.5f) * pixel; // 0 at the stalk's end, 1 at the top edge
        const float s = (t - kBase) / (kTip - kBase);       // 0 at the blade's base, 1 at its tip
        for (int col = 0; col < size; ++col) {
            const float x = (float(col) + 0.5f) * pixel - 0.5f;
            const float ax = std::abs(x);

            float bladeDistance = -1;
            float halfWidth = 0;
            const bool spray = !drawn && look == TreeLook::Conifer;
            if (s > 0 && s < 1) {
                if (drawn) {
                    halfWidth = std::clamp(drawnHalfWidth(blade, s), 0.0f, 0.37f);
                } else if (look == TreeLook::Broadleaf || look == TreeLook::GroundCover) {
                    halfWidth = kHalfWidth * std::sin(kPi * std::pow(s, 0.8f)) * (1.0f - 0.25f * s);
                    float tooth = std::abs(2.0f * (s * 18.0f - std::floor(s * 18.0f)) - 1.0f); // serration
                    halfWidth *= 1.0f - 0.035f * tooth;
                    if (look == TreeLook::Broadleaf) { // the drawn lobes (leaf_blade.glsl)
                        const float f = s * 4.5f - std::floor(s * 4.5f);
                        halfWidth *= 0.68f + 1.28f * f * (1 - f);
                    }
                } else {
                    halfWidth = lookHalfWidth(look, s);
                }
                bladeDistance = halfWidth - ax;
            }
            float stalkDistance = -1;
            if (t < kBase + 0.03f)
                stalkDistance = 0.012f + 0.006f * clamp01(t / kBase) - ax;
            const float distance = spray ? needleSprayDistance(s, ax, pixel) : std::max(bladeDistance, stalkDistance);
            const float coverage = clamp01(distance * float(size) + 0.5f);

            // A pale neutral green with soft blotches; tinted per leaf at draw time.
            float blotch = periodicFbm(x + 0.5f, t, 6, 6, kLeafSalt);
            float light = 0.90f + 0.16f * (blotch - 0.5f);
            float r = 0.78f * light, g = 0.88f * light, b = 0.66f * light;

            if (coverage > 0) {
                float vein = 0;
                float midribWidth = 0.010f * (1.0f - 0.6f * clamp01(s)) + 0.7f * pixel;
                vein = std::max(vein, smoothstep(midribWidth, midribWidth * 0.4f, ax));
                if (s > 0.02f && halfWidth > 0 && !spray) {
                    float phase = s * kVeinsAlong - ax * kVeinsSlant;
                    float lineDistance = std::abs(phase - std::round(phase)) / veinGradient;
                    float width = 0.0035f + 0.6f * pixel;
                    float towardEdge = clamp01(1.0f - ax / halfWidth);
                    vein = std::max(vein, smoothstep(width, width * 0.3f, lineDistance) * std::sqrt(towardEdge));
                }
                if (stalkDistance > 0 && s <= 0)
                    vein = 1;
                float edge = smoothstep(0.0f, 0.03f, distance);
                float shade = 0.88f + 0.12f * edge;
                r = (r + (0.93f - r) * vein) * shade;
                g = (g + (0.96f - g) * vein) * shade;
                b = (b + (0.80f - b) * vein) * shade;
            }
            uint8_t* p = &image.rgba[(size_t(row) * size + col) * 4];
            p[0] = toByte(r);
            p[1] = toByte(g);
            p[2] = toByte(b);
            p[3] = toByte(coverage);
        }
    }
    return image;
}

namespace {

// One texel of a bark: its colour (sRGB-ish, before the species' tint) and relief height.
struct BarkTexel {
    float r, g, b;
    float height;
};

// A cell of a (cellsU x cellsV) grid over the unit square: its index (wrapped, so the grid tiles) and
// the point's place inside it, each coordinate in [0, 1).
struct Cell {
    int64_t i, j;
    float x, y;
};

Cell cellAt(float u, float v, int cellsU, int cellsV)
{
    const float cu = u * float(cellsU), cv = v * float(cellsV);
    const float fu = std::floor(cu), fv = std::floor(cv);
    return {wrap(int64_t(fu), cellsU), wrap(int64_t(fv), cellsV), cu - fu, cv - fv};
}

// Every term below is periodic in u and v with period 1 (integer lattice periods, integer furrow and
// cell counts), which is what makes each bark tile.
BarkTexel broadleafBark(float u, float v)
{
    constexpr int kFurrows = 9;
    float warp = 0.9f * (periodicFbm(u, v, 4, 2, kBarkSalt) - 0.5f);
    float phase = u * float(kFurrows) + warp;
    float ridge = std::abs(2.0f * (phase - std::floor(phase)) - 1.0f); // 0 mid-furrow, 1 on a plate
    float plate = 0.30f + 0.70f * smoothstep(0.08f, 0.55f, ridge);
    // Grain stretched along v: many cells around, few along.
    float grain = periodicFbm(u, v, 48, 6, kBarkSalt + 16);
    // Horizontal cracks breaking the plates.
    float crackNoise = periodicNoise(phase * 1.0f, v * 7.0f, kFurrows, 7, kBarkSalt + 32);
    float crack = 1.0f - 0.45f * smoothstep(0.70f, 0.80f, crackNoise) * smoothstep(0.3f, 0.6f, ridge);
    float luminance = plate * (0.78f + 0.40f * (grain - 0.5f)) * crack;
    // A cool grey with a faint warm cast (the species' tint gives the hue).
    return {0.88f * luminance, 0.86f * luminance, 0.82f * luminance, plate * crack};
}

BarkTexel birchBark(float u, float v)
{
    // Chalk white with a faint warm grain.
    float grain = periodicFbm(u, v, 24, 8, kBarkSalt + 64);
    float light = 0.90f + 0.10f * (grain - 0.5f);
    float r = 0.96f * light, g = 0.95f * light, b = 0.91f * light;
    float height = 0.8f + 0.03f * grain; // smooth skin: the relief is the marks'
    // Lenticels: one short dark horizontal dash per cell (5 around, 28 along), placed by the cell's hash.
    Cell c = cellAt(u, v, 5, 40);
    float centre = 0.25f + 0.5f * lattice(c.i, c.j, kBarkSalt + 65);
    float halfLength = 0.15f + 0.3f * lattice(c.i, c.j, kBarkSalt + 66);
    float along = std::abs(c.x - 0.5f) / halfLength;
    float across = std::abs(c.y - centre) / 0.12f;
    float dash = smoothstep(1.0f, 0.6f, std::max(along, across)) * float(lattice(c.i, c.j, kBarkSalt + 67) < 0.7f);
    // Ragged black patches, wider around than along, and the greyer skin near them.
    float patchNoise = periodicFbm(u, v, 3, 9, kBarkSalt + 68);
    float patch = smoothstep(0.68f, 0.72f, patchNoise);
    float grey = smoothstep(0.58f, 0.70f, patchNoise) * 0.3f;
    float dark = std::max(dash * 0.75f, patch * 0.9f);
    float mark = 0.10f + 0.06f * grain; // the marks' near-black
    r = (r * (1 - grey) + 0.55f * grey) * (1 - dark) + mark * dark;
    g = (g * (1 - grey) + 0.54f * grey) * (1 - dark) + mark * dark;
    b = (b * (1 - grey) + 0.50f * grey) * (1 - dark) + 0.9f * mark * dark;
    height -= 0.15f * dash + 0.15f * patch * (0.6f + 0.8f * grain);
    return {r, g, b, clamp01(height)};
}

BarkTexel coniferBark(float u, float v)
{
    // Scaly plates: strongly warped vertical furrows crossed by frequent horizontal cracks.
    constexpr int kFurrows = 6, kCracks = 11;
    float warp = 1.4f * (periodicFbm(u, v, 3, 3, kBarkSalt + 96) - 0.5f);
    float phase = u * float(kFurrows) + warp;
    float ridge = std::abs(2.0f * (phase - std::floor(phase)) - 1.0f);
    float crackPhase = v * float(kCracks) + 0.8f * periodicFbm(u, v, 6, 2, kBarkSalt + 97) +
                       0.5f * lattice(wrap(int64_t(std::floor(phase)), kFurrows), 0, kBarkSalt + 98);
    float crackRidge = std::abs(2.0f * (crackPhase - std::floor(crackPhase)) - 1.0f);
    float plate = smoothstep(0.10f, 0.40f, ridge) * smoothstep(0.05f, 0.25f, crackRidge);
    float grain = periodicFbm(u, v, 32, 8, kBarkSalt + 99);
    float flake = periodicFbm(u, v, 12, 12, kBarkSalt + 100);
    // Orange-red on the plates' faces, dark brown in the furrows.
    float face = 0.78f + 0.35f * (grain - 0.5f) + 0.25f * (flake - 0.5f);
    float r = 0.30f + (1.00f * face - 0.30f) * plate;
    float g = 0.20f + (0.62f * face - 0.20f) * plate;
    float b = 0.15f + (0.46f * face - 0.15f) * plate;
    return {r, g, b, clamp01(plate * (0.85f + 0.3f * (flake - 0.5f)))};
}

BarkTexel poplarBark(float u, float v)
{
    // Smooth pale grey-green skin with faint horizontal banding.
    float grain = periodicFbm(u, v, 16, 6, kBarkSalt + 128);
    float band = periodicFbm(u, v, 2, 40, kBarkSalt + 129);
    float light = 0.84f + 0.10f * (grain - 0.5f) + 0.06f * (band - 0.5f);
    float r = 0.86f * light, g = 0.90f * light, b = 0.80f * light;
    // Dark diamond lenticels, one in some cells (4 around, 9 along), and small dashes everywhere.
    Cell c = cellAt(u, v, 4, 9);
    float cu = 0.3f + 0.4f * lattice(c.i, c.j, kBarkSalt + 130), cv = 0.3f + 0.4f * lattice(c.i, c.j, kBarkSalt + 131);
    float size = 0.12f + 0.12f * lattice(c.i, c.j, kBarkSalt + 132);
    float diamond = std::abs(c.x - cu) / (1.3f * size) + std::abs(c.y - cv) / size;
    float mark = smoothstep(1.0f, 0.75f, diamond) * float(lattice(c.i, c.j, kBarkSalt + 133) < 0.55f);
    Cell d = cellAt(u, v, 10, 36);
    float dash = smoothstep(1.0f, 0.5f, std::max(std::abs(d.x - 0.5f) / 0.3f, std::abs(d.y - 0.5f) / 0.12f)) *
                 float(lattice(d.i, d.j, kBarkSalt + 134) < 0.5f);
    float dark = std::max(0.85f * mark, 0.45f * dash);
    r = r * (1 - dark) + 0.18f * dark;
    g = g * (1 - dark) + 0.17f * dark;
    b = b * (1 - dark) + 0.15f * dark;
    return {r, g, b, clamp01(0.8f + 0.1f * grain - 0.5f * mark - 0.2f * dash)};
}

BarkTexel barkTexel(TreeLook look, float u, float v)
{
    switch (look) {
    case TreeLook::Birch: return birchBark(u, v);
    case TreeLook::Conifer: return coniferBark(u, v);
    case TreeLook::Poplar: return poplarBark(u, v);
    default: return broadleafBark(u, v);
    }
}

// Each texel of a size x size bark, rows from the top.
template <typename F>
void forEachBarkTexel(int size, TreeLook look, F&& f)
{
    assert(size >= 16 && size <= 4096);
    for (int row = 0; row < size; ++row) {
        const float v = (float(row) + 0.5f) / float(size);
        for (int col = 0; col < size; ++col)
            f(size_t(row) * size_t(size) + size_t(col), barkTexel(look, (float(col) + 0.5f) / float(size), v));
    }
}

} // namespace

Image makeBarkTexture(int size, TreeLook look)
{
    Image image{size, size, std::vector<uint8_t>(size_t(size) * size * 4)};
    forEachBarkTexel(size, look, [&](size_t i, const BarkTexel& t) {
        uint8_t* p = &image.rgba[i * 4];
        p[0] = toByte(t.r);
        p[1] = toByte(t.g);
        p[2] = toByte(t.b);
        p[3] = 255;
    });
    return image;
}

std::vector<float> makeBarkHeight(int size, TreeLook look)
{
    std::vector<float> height(size_t(size) * size_t(size));
    forEachBarkTexel(size, look, [&](size_t i, const BarkTexel& t) { height[i] = t.height; });
    return height;
}

Image makeBarkNormalMap(int size, TreeLook look)
{
    const std::vector<float> h = makeBarkHeight(size, look);
    Image image{size, size, std::vector<uint8_t>(size_t(size) * size * 4)};
    auto at = [&](int col, int row) { return h[size_t(wrap(row, size)) * size_t(size) + size_t(wrap(col, size))]; };
    // The relief's depth in texels of the 256-texel tile: about a furrow's depth next to its width.
    const float strength = 6.0f * float(size) / 256.0f;
    for (int row = 0; row < size; ++row)
        for (int col = 0; col < size; ++col) {
            // Central differences across the wrap, so the normal map tiles as the height does.
            float du = 0.5f * (at(col + 1, row) - at(col - 1, row)) * strength;
            float dv = 0.5f * (at(col, row + 1) - at(col, row - 1)) * strength;
            glm::vec3 n = glm::normalize(glm::vec3(-du, dv, 1.0f)); // +y up the image, toward -v
            uint8_t* p = &image.rgba[(size_t(row) * size + col) * 4];
            p[0] = toByte(n.x * 0.5f + 0.5f);
            p[1] = toByte(n.y * 0.5f + 0.5f);
            p[2] = toByte(n.z * 0.5f + 0.5f);
            p[3] = 255;
        }
    return image;
}

std::vector<uint8_t> encodePng(const Image& image)
{
    std::vector<uint8_t> png;
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() != size_t(image.width) * size_t(image.height) * 4)
        return png;
    auto append = [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<uint8_t>*>(context);
        const auto* bytes = static_cast<const uint8_t*>(data);
        out->insert(out->end(), bytes, bytes + size);
    };
    if (stbi_write_png_to_func(append, &png, image.width, image.height, 4, image.rgba.data(), image.width * 4) == 0)
        png.clear();
    return png;
}

} // namespace engine
