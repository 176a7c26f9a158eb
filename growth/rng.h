// Sylva's random numbers: the only source of randomness in growth and scene expansion.
//
// hash64 derives seeds (SplitMix64 finalizer over the combined words), Pcg32 draws streams (O'Neill's
// PCG-XSH-RR 64/32). Both are defined bit for bit here, so a seed gives the same tree with every
// compiler and standard library; std::*_distribution is never used (its output is library-specific).
// A Pcg32 is a value type: copy it to fork, never share one between threads.
#pragma once

#include <cstdint>

namespace growth {

// SplitMix64's finalizer: a bijective 64-bit mix.
constexpr uint64_t mix64(uint64_t x)
{
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

// Seed of a child stream: hash64(parentSeed, index). Order matters: hash64(a, b) != hash64(b, a).
constexpr uint64_t hash64(uint64_t a, uint64_t b)
{
    return mix64(mix64(a) ^ (b + 0x632be59bd9b4e019ull + (a << 6) + (a >> 2)));
}

constexpr uint64_t hash64(uint64_t a, uint64_t b, uint64_t c)
{
    return hash64(hash64(a, b), c);
}

class Pcg32 {
public:
    constexpr Pcg32() : Pcg32(0) {}
    constexpr explicit Pcg32(uint64_t seed, uint64_t stream = 0x14057b7ef767814full)
        : state_(0), inc_((stream << 1u) | 1u)
    {
        next();
        state_ += seed;
        next();
    }

    constexpr uint32_t next()
    {
        uint64_t old = state_;
        state_ = old * 6364136223846793005ull + inc_;
        uint32_t xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
        uint32_t rot = uint32_t(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
    }

    // Uniform in [0, 1): the top 24 bits, so every value is exact in a float.
    constexpr float uniform() { return float(next() >> 8) * (1.0f / 16777216.0f); }

    // Uniform in [lo, hi).
    constexpr float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }

    // Uniform integer in [lo, hi], inclusive; requires lo <= hi. Lemire's multiply-shift (tiny bias
    // below 2^-32 for the small ranges we use, and identical everywhere).
    constexpr int uniformInt(int lo, int hi)
    {
        uint64_t span = uint64_t(int64_t(hi) - int64_t(lo)) + 1u;
        return int(int64_t(lo) + int64_t((uint64_t(next()) * span) >> 32));
    }

private:
    uint64_t state_;
    uint64_t inc_;
};

} // namespace growth
