#include "growth/rng.h"

#include <gtest/gtest.h>

#include <set>

using namespace growth;

TEST(Pcg32, MatchesTheReferenceImplementation)
{
    // pcg32_srandom_r(&rng, 42, 54) from the PCG reference (pcg32-demo).
    Pcg32 rng(42, 54);
    EXPECT_EQ(rng.next(), 0xa15c02b7u);
    EXPECT_EQ(rng.next(), 0x7b47f409u);
    EXPECT_EQ(rng.next(), 0xba1d3330u);
    EXPECT_EQ(rng.next(), 0x83d2f293u);
}

TEST(Pcg32, UniformStaysInItsRange)
{
    Pcg32 rng(1);
    for (int i = 0; i < 10000; ++i) {
        float u = rng.uniform();
        ASSERT_GE(u, 0.0f);
        ASSERT_LT(u, 1.0f);
        int k = rng.uniformInt(-3, 4);
        ASSERT_GE(k, -3);
        ASSERT_LE(k, 4);
    }
}

TEST(Pcg32, UniformIntReachesBothEnds)
{
    Pcg32 rng(9);
    std::set<int> seen;
    for (int i = 0; i < 1000; ++i)
        seen.insert(rng.uniformInt(8, 16));
    EXPECT_EQ(seen.size(), 9u);
    EXPECT_EQ(*seen.begin(), 8);
    EXPECT_EQ(*seen.rbegin(), 16);
}

TEST(Hash64, DependsOnOrderAndOnEveryWord)
{
    EXPECT_NE(hash64(1, 2), hash64(2, 1));
    EXPECT_NE(hash64(1, 2), hash64(1, 3));
    EXPECT_NE(hash64(0, 0), hash64(0, 1));
    EXPECT_EQ(hash64(5, 6), hash64(5, 6));
}
