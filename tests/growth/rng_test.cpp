// growth/rng.h promises bit-exact, platform-independent seeds and streams: these tests pin its values
// against the published reference generators and check the statistical properties growth relies on
// (child seeds that differ in every bit, streams that do not follow each other).
#include "growth/rng.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>
#include <vector>

using namespace growth;

namespace {

constexpr uint64_t kGolden = 0x9e3779b97f4a7c15ull; // SplitMix64's increment

// Pearson's chi-square statistic of `counts` against a uniform expectation.
template <size_t N>
double chiSquare(const std::array<int, N>& counts)
{
    double total = 0;
    for (int c : counts)
        total += c;
    const double expected = total / double(N);
    double chi = 0;
    for (int c : counts)
        chi += (c - expected) * (c - expected) / expected;
    return chi;
}

// The share of hashes over `samples` inputs in which each output bit flipped when `flip` changed the
// input: a good mix flips every output bit about half the time.
template <class Flip>
std::array<double, 64> flipRates(int samples, Flip flip)
{
    std::array<int, 64> flips{};
    for (int i = 0; i < samples; ++i) {
        const uint64_t changed = flip(uint64_t(i));
        for (int bit = 0; bit < 64; ++bit)
            flips[size_t(bit)] += int((changed >> bit) & 1u);
    }
    std::array<double, 64> rates{};
    for (size_t bit = 0; bit < 64; ++bit)
        rates[bit] = double(flips[bit]) / samples;
    return rates;
}

void expectBalanced(const std::array<double, 64>& rates, const char* what)
{
    for (size_t bit = 0; bit < 64; ++bit) {
        EXPECT_GT(rates[bit], 0.4) << what << ", output bit " << bit;
        EXPECT_LT(rates[bit], 0.6) << what << ", output bit " << bit;
    }
}

} // namespace

// mix64(k * increment) is the (k+1)-th output of Vigna's splitmix64.c seeded with 0.
static_assert(mix64(0) == 0xe220a8397b1dcdafull);
static_assert(mix64(kGolden) == 0x6e789e6aa1b965f4ull);
static_assert(mix64(2 * kGolden) == 0x06c45d188009454full);

TEST(Mix64, MatchesSplitMix64)
{
    uint64_t state = 0;
    const uint64_t reference[] = {0xe220a8397b1dcdafull, 0x6e789e6aa1b965f4ull, 0x06c45d188009454full};
    for (uint64_t expected : reference) {
        EXPECT_EQ(mix64(state), expected);
        state += kGolden;
    }
}

TEST(Mix64, NeverMapsTwoInputsToOneOutput)
{
    // A bijection on 64 bits: no collisions among consecutive inputs, nor with the higher powers of two.
    std::set<uint64_t> seen;
    for (uint64_t x = 0; x < 20000; ++x)
        seen.insert(mix64(x));
    for (int bit = 15; bit < 64; ++bit)
        seen.insert(mix64(uint64_t(1) << bit));
    EXPECT_EQ(seen.size(), 20000u + 49u);
}

// Pinned seeds: every tree's shape derives from these, so they must never drift.
static_assert(hash64(0, 0) == 0x988ec8e37f1ff94full);
static_assert(hash64(1, 2) == 0x01ce0a687aada258ull);

TEST(Hash64, HasThePinnedValues)
{
    EXPECT_EQ(hash64(0, 0), 0x988ec8e37f1ff94full);
    EXPECT_EQ(hash64(5, 6), 0xb7f9c8f1ae1ff678ull);
    EXPECT_EQ(hash64(6, 5), 0xe7f7d099bf281c5bull);
    EXPECT_EQ(hash64(~uint64_t(0), 0), 0xc132e686ee0a136dull);
    EXPECT_EQ(hash64(1, 2, 3), 0xd0101d6e03bd8e86ull);
}

TEST(Hash64, ThreeWordsChainTwoWordHashes)
{
    for (uint64_t a = 0; a < 8; ++a)
        for (uint64_t b = 0; b < 8; ++b)
            EXPECT_EQ(hash64(a, b, a * 31 + b), hash64(hash64(a, b), a * 31 + b));
}

TEST(Hash64, DependsOnTheOrderOfItsWords)
{
    for (uint64_t a = 0; a < 64; ++a)
        for (uint64_t b = a + 1; b < 64; ++b)
            ASSERT_NE(hash64(a, b), hash64(b, a)) << a << ", " << b;
    EXPECT_NE(hash64(1, 2, 3), hash64(3, 2, 1));
    EXPECT_NE(hash64(1, 2, 3), hash64(1, 3, 2));
}

TEST(Hash64, ChildSeedsOfOneParentAreDistinct)
{
    // A tree's branches and a scene's trees take hash64(parent, index) for consecutive indices.
    for (uint64_t parent : {uint64_t(0), uint64_t(1), uint64_t(0xdeadbeef)}) {
        std::set<uint64_t> seen;
        for (uint64_t i = 0; i < 5000; ++i)
            seen.insert(hash64(parent, i));
        EXPECT_EQ(seen.size(), 5000u) << "parent " << parent;
    }
}

TEST(Hash64, OneFlippedInputBitFlipsHalfTheOutputBits)
{
    // Avalanche, for a low, a middle and a high bit of either word.
    for (int bit : {0, 31, 63}) {
        const uint64_t m = uint64_t(1) << bit;
        expectBalanced(flipRates(2000, [&](uint64_t i) { return hash64(i, 7) ^ hash64(i ^ m, 7); }), "first word");
        expectBalanced(flipRates(2000, [&](uint64_t i) { return hash64(7, i) ^ hash64(7, i ^ m); }), "second word");
    }
}

TEST(Hash64, OutputBitsAreSetHalfTheTime)
{
    // Consecutive child indices give seeds whose every bit is a fair coin.
    expectBalanced(flipRates(4000, [](uint64_t i) { return hash64(42, i); }), "hash64(42, i)");
}

TEST(Pcg32, MatchesTheReferenceImplementation)
{
    // pcg32_srandom_r(&rng, 42, 54) from the PCG reference (pcg32-demo).
    Pcg32 rng(42, 54);
    EXPECT_EQ(rng.next(), 0xa15c02b7u);
    EXPECT_EQ(rng.next(), 0x7b47f409u);
    EXPECT_EQ(rng.next(), 0xba1d3330u);
    EXPECT_EQ(rng.next(), 0x83d2f293u);
}

TEST(Pcg32, ACopyForksTheStream)
{
    Pcg32 rng(11);
    rng.next();
    Pcg32 fork = rng;
    std::vector<uint32_t> a, b;
    for (int i = 0; i < 100; ++i)
        a.push_back(rng.next());
    for (int i = 0; i < 100; ++i)
        b.push_back(fork.next());
    EXPECT_EQ(a, b) << "a copy continues where the original was";
    EXPECT_EQ(Pcg32(11).next(), Pcg32(11).next()) << "a seed gives one sequence";
}

TEST(Pcg32, SeedsAndStreamsGiveUnrelatedSequences)
{
    // Draws of two generators agree on a 32-bit word about never, and their top bits agree half the time.
    auto agreement = [](Pcg32 x, Pcg32 y) {
        int equalWords = 0, equalTopBits = 0;
        for (int i = 0; i < 4000; ++i) {
            uint32_t u = x.next(), v = y.next();
            equalWords += u == v;
            equalTopBits += (u >> 31) == (v >> 31);
        }
        EXPECT_EQ(equalWords, 0);
        return equalTopBits / 4000.0;
    };
    EXPECT_NEAR(agreement(Pcg32(1), Pcg32(2)), 0.5, 0.05) << "adjacent seeds";
    EXPECT_NEAR(agreement(Pcg32(1, 1), Pcg32(1, 2)), 0.5, 0.05) << "one seed, two streams";
    EXPECT_NEAR(agreement(Pcg32(hash64(9, 0)), Pcg32(hash64(9, 1))), 0.5, 0.05) << "sibling seeds";
}

TEST(Pcg32, UniformStaysInItsRangeOnTheFloatGrid)
{
    Pcg32 rng(1);
    for (int i = 0; i < 10000; ++i) {
        float u = rng.uniform();
        ASSERT_GE(u, 0.0f);
        ASSERT_LT(u, 1.0f);
        ASSERT_EQ(u * 16777216.0f, std::floor(u * 16777216.0f)) << "a multiple of 2^-24";
        float w = rng.uniform(-2.0f, 3.0f);
        ASSERT_GE(w, -2.0f);
        ASSERT_LT(w, 3.0f);
        int k = rng.uniformInt(-3, 4);
        ASSERT_GE(k, -3);
        ASSERT_LE(k, 4);
    }
}

TEST(Pcg32, UniformIsEvenlySpread)
{
    // 16 buckets, 32000 draws: chi-square with 15 degrees of freedom stays under 37.7 (p = 0.001).
    Pcg32 rng(5);
    std::array<int, 16> buckets{};
    double sum = 0;
    for (int i = 0; i < 32000; ++i) {
        float u = rng.uniform();
        sum += u;
        buckets[size_t(u * 16.0f)]++;
    }
    EXPECT_LT(chiSquare(buckets), 37.7);
    EXPECT_NEAR(sum / 32000.0, 0.5, 0.01);
}

TEST(Pcg32, UniformIntHitsEveryValueEvenly)
{
    Pcg32 rng(9);
    std::array<int, 9> counts{};
    for (int i = 0; i < 18000; ++i)
        counts[size_t(rng.uniformInt(8, 16) - 8)]++;
    for (int c : counts)
        EXPECT_GT(c, 0);
    // 8 degrees of freedom: under 26.1 at p = 0.001.
    EXPECT_LT(chiSquare(counts), 26.1);
    Pcg32 one(3);
    EXPECT_EQ(one.uniformInt(5, 5), 5) << "a one-value range";
}
