#include "texture_gen.h"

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

Image makeLeafTexture(int size, std::span<const float> blade)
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
            if (s > 0 && s < 1) {
                if (drawn) {
                    halfWidth = std::clamp(drawnHalfWidth(blade, s), 0.0f, 0.37f);
                } else {
                    halfWidth = kHalfWidth * std::sin(kPi * std::pow(s, 0.8f)) * (1.0f - 0.25f * s);
                    float tooth = std::abs(2.0f * (s * 18.0f - std::floor(s * 18.0f)) - 1.0f); // serration
                    halfWidth *= 1.0f - 0.035f * tooth;
                }
                bladeDistance = halfWidth - ax;
            }
            float stalkDistance = -1;
            if (t < kBase + 0.03f)
                stalkDistance = 0.012f + 0.006f * clamp01(t / kBase) - ax;
            const float distance = std::max(bladeDistance, stalkDistance);
            const float coverage = clamp01(distance * float(size) + 0.5f);

            // A pale neutral green with soft blotches; tinted per leaf at draw time.
            float blotch = periodicFbm(x + 0.5f, t, 6, 6, kLeafSalt);
            float light = 0.90f + 0.16f * (blotch - 0.5f);
            float r = 0.78f * light, g = 0.88f * light, b = 0.66f * light;

            if (coverage > 0) {
                float vein = 0;
                float midribWidth = 0.010f * (1.0f - 0.6f * clamp01(s)) + 0.7f * pixel;
                vein = std::max(vein, smoothstep(midribWidth, midribWidth * 0.4f, ax));
                if (s > 0.02f && halfWidth > 0) {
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

Image makeBarkTexture(int size)
{
    assert(size >= 16 && size <= 4096);
    Image image{size, size, std::vector<uint8_t>(size_t(size) * size * 4)};
    // Every term below is periodic in u and v with period 1 (integer lattice periods and an integer
    // furrow count), which is what makes the texture tile.
    constexpr int kFurrows = 9;
    for (int row = 0; row < size; ++row) {
        const float v = (float(row) + 0.5f) / float(size);
        for (int col = 0; col < size; ++col) {
            const float u = (float(col) + 0.5f) / float(size);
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
            uint8_t* p = &image.rgba[(size_t(row) * size + col) * 4];
            p[0] = toByte(0.92f * luminance);
            p[1] = toByte(0.86f * luminance);
            p[2] = toByte(0.78f * luminance);
            p[3] = 255;
        }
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
