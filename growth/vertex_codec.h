// The compact bark vertex's fields (bark_mesher.h, BarkVertex): positions as unorm16 in a box,
// unit normals octahedral in two snorm16, uv as half floats. Every function is exact integer or IEEE
// arithmetic, so the same input gives the same bytes on every machine and thread.
//
// Precision: a position is at most half a step, extent / 131070 per axis, from the float it encodes
// (0.15 mm on a 20 m tree); an octahedral snorm16 normal is within 0.035 degrees; a half float has 11
// significant bits (u around a branch to 1/2048, v along it to 1/1024 of its value). The leaf's
// orientation (leaves.h, LeafInstance) is a quaternion in 32 bits, within 0.25 degrees.
#pragma once

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/packing.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace growth {

// An axis-aligned box that positions are quantized in: origin + q / 65535 * extent.
struct VertexBox {
    glm::vec3 origin{0};
    glm::vec3 extent{0};
    bool operator==(const VertexBox&) const = default;
};

// The box of points [lo, hi]; a flat axis gets a tiny extent, so every point encodes.
inline VertexBox boxOf(glm::vec3 lo, glm::vec3 hi)
{
    if (!(lo.x <= hi.x)) // nothing inside
        return {};
    return {lo, glm::max(hi - lo, glm::vec3(1e-6f))};
}

// Clamps to [lo, hi] with comparisons, which compile to minss/maxss (std::fmin is a libm call at the
// baseline x86-64 level, a fifth of the mesher's time); NaN becomes lo.
inline float clampTo(float x, float lo, float hi) { return x > lo ? (x < hi ? x : hi) : lo; }

// Rounded half up (the clamped value is never negative): a truncation, not a libm call.
inline uint16_t quantize(float p, float origin, float extent)
{
    return uint16_t(clampTo((p - origin) / extent, 0.0f, 1.0f) * 65535.0f + 0.5f);
}

inline void encodePosition(glm::vec3 p, const VertexBox& box, uint16_t* q)
{
    for (int a = 0; a < 3; ++a)
        q[a] = quantize(p[a], box.origin[a], box.extent[a]);
}

// encodePosition for many points of one box: a multiplication where encodePosition divides (so a
// position may round to the neighbouring step where the two differ in the last bit).
struct Quantizer {
    explicit Quantizer(const VertexBox& box) : origin(box.origin), scale(65535.0f / box.extent) {}
    void encode(glm::vec3 p, uint16_t* q) const
    {
        const glm::vec3 t = (p - origin) * scale;
        for (int a = 0; a < 3; ++a)
            q[a] = uint16_t(clampTo(t[a], 0.0f, 65535.0f) + 0.5f);
    }
    glm::vec3 origin, scale;
};

inline glm::vec3 decodePosition(const uint16_t* q, const VertexBox& box)
{
    return box.origin + glm::vec3(float(q[0]), float(q[1]), float(q[2])) * (box.extent / 65535.0f);
}

// Rounded half away from zero, as lround would.
inline int16_t snorm16(float x)
{
    const float s = clampTo(x, -1.0f, 1.0f) * 32767.0f;
    return int16_t(s + (s >= 0 ? 0.5f : -0.5f));
}

// IEEE half from float, rounded to nearest even (bit arithmetic: glm's converter costs the mesher a
// third of its time). Values from 65520 on become infinity; subnormals round half up.
inline uint16_t toHalf(float f)
{
    uint32_t x;
    std::memcpy(&x, &f, 4);
    const uint32_t sign = (x >> 16) & 0x8000u;
    x &= 0x7fffffffu;
    if (x >= 0x477ff000u) // 65520 and above, infinity, NaN
        return uint16_t(sign | (x > 0x7f800000u ? 0x7e00u : 0x7c00u));
    if (x < 0x38800000u) { // below 2^-14: a subnormal half, in units of 2^-24
        float a;
        std::memcpy(&a, &x, 4);
        return uint16_t(sign | uint32_t(a * 16777216.0f + 0.5f));
    }
    x += 0xc8000fffu + ((x >> 13) & 1u); // rebias the exponent (-112 << 23, mod 2^32) and round
    return uint16_t(sign | (x >> 13));
}

// A unit vector on the octahedron, unfolded to the square [-1, 1]^2.
inline void encodeNormal(glm::vec3 n, int16_t* out)
{
    const float l1 = std::fabs(n.x) + std::fabs(n.y) + std::fabs(n.z);
    float x = l1 > 0 ? n.x / l1 : 0.0f, y = l1 > 0 ? n.y / l1 : 0.0f;
    if (n.z < 0) {
        const float fx = (1.0f - std::fabs(y)) * (x >= 0 ? 1.0f : -1.0f);
        const float fy = (1.0f - std::fabs(x)) * (y >= 0 ? 1.0f : -1.0f);
        x = fx;
        y = fy;
    }
    out[0] = snorm16(x);
    out[1] = snorm16(y);
}

inline glm::vec3 decodeNormal(const int16_t* in)
{
    const float x = clampTo(float(in[0]) / 32767.0f, -1.0f, 1.0f), y = clampTo(float(in[1]) / 32767.0f, -1.0f, 1.0f);
    glm::vec3 n(x, y, 1.0f - std::fabs(x) - std::fabs(y));
    const float t = n.z < 0 ? -n.z : 0.0f;
    n.x += n.x >= 0 ? -t : t;
    n.y += n.y >= 0 ? -t : t;
    return glm::normalize(n);
}

inline void encodeUv(glm::vec2 uv, uint16_t* out)
{
    out[0] = toHalf(uv.x);
    out[1] = toHalf(uv.y);
}

inline glm::vec2 decodeUv(const uint16_t* in) { return {glm::unpackHalf1x16(in[0]), glm::unpackHalf1x16(in[1])}; }

// A unit quaternion (x, y, z, w) in 32 bits, "smallest three": the largest component's index in the top
// two bits, made positive (q and -q are the same rotation), and the other three, each within
// +-1/sqrt(2), in 10 bits each from high to low in index order. Within 0.25 degrees of rotation.
inline constexpr float kQuaternionRange = 0.70710678f; // 1 / sqrt(2)

inline uint32_t encodeQuaternion(glm::vec4 q)
{
    int largest = 0;
    for (int i = 1; i < 4; ++i)
        if (std::fabs(q[i]) > std::fabs(q[largest]))
            largest = i;
    const float sign = q[largest] < 0 ? -1.0f : 1.0f;
    uint32_t bits = uint32_t(largest) << 30;
    int shift = 20;
    for (int i = 0; i < 4; ++i) {
        if (i == largest)
            continue;
        const float t = clampTo(sign * q[i] * (0.5f / kQuaternionRange) + 0.5f, 0.0f, 1.0f);
        bits |= uint32_t(t * 1023.0f + 0.5f) << shift;
        shift -= 10;
    }
    return bits;
}

inline glm::vec4 decodeQuaternion(uint32_t bits)
{
    const int largest = int(bits >> 30);
    glm::vec4 q(0);
    float sum = 0;
    int shift = 20;
    for (int i = 0; i < 4; ++i) {
        if (i == largest)
            continue;
        const float c = (float((bits >> shift) & 1023u) * (2.0f / 1023.0f) - 1.0f) * kQuaternionRange;
        q[i] = c;
        sum += c * c;
        shift -= 10;
    }
    q[largest] = std::sqrt(std::max(1.0f - sum, 0.0f));
    return q;
}

} // namespace growth
