// The compact bark vertex's precision (growth/vertex_codec.h): what each field costs, measured.
#include "growth/bark_mesher.h"
#include "growth/rng.h"
#include "growth/tree_builder.h"
#include "growth/vertex_codec.h"

#include "test_trees.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace growth;

namespace {

constexpr float kDegrees = 57.2957795f;

float angleDegrees(glm::vec3 a, glm::vec3 b)
{
    return std::acos(std::fmin(std::fmax(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f), 1.0f)) * kDegrees;
}

} // namespace

TEST(VertexCodec, PositionsAreWithinHalfAStepOfTheirBox)
{
    const VertexBox box = boxOf({-3, 0, -2}, {4, 21, 5});
    Pcg32 rng(5);
    float worst = 0;
    for (int i = 0; i < 100000; ++i) {
        glm::vec3 p(rng.uniform(-3, 4), rng.uniform(0, 21), rng.uniform(-2, 5));
        uint16_t q[3];
        encodePosition(p, box, q);
        const glm::vec3 d = glm::abs(decodePosition(q, box) - p) / box.extent;
        worst = std::fmax(worst, std::fmax(d.x, std::fmax(d.y, d.z)));
    }
    // Half a step, 1 / 131070 of the extent, plus float rounding.
    EXPECT_LE(worst, 0.5f / 65535.0f + 1e-6f);
    // The corners decode exactly onto the box's faces.
    uint16_t lo[3], hi[3];
    encodePosition(box.origin, box, lo);
    encodePosition(box.origin + box.extent, box, hi);
    EXPECT_EQ(lo[0], 0);
    EXPECT_EQ(hi[1], 65535);
}

TEST(VertexCodec, OctahedralNormalsAreWithinFiveHundredthsOfADegree)
{
    Pcg32 rng(9);
    float worst = 0;
    const glm::vec3 axes[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {1, 1, -1}, {-1, 0, -1}};
    auto check = [&](glm::vec3 n) {
        int16_t e[2];
        encodeNormal(n, e);
        const glm::vec3 d = decodeNormal(e);
        EXPECT_NEAR(glm::length(d), 1.0f, 1e-5f);
        worst = std::fmax(worst, angleDegrees(n, d));
    };
    for (glm::vec3 a : axes)
        check(glm::normalize(a));
    for (int i = 0; i < 100000; ++i) {
        glm::vec3 n(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        if (glm::length(n) > 1e-3f)
            check(glm::normalize(n));
    }
    EXPECT_LT(worst, 0.05f);
    std::printf("octahedral snorm16 normals: at most %.4f degrees off\n", worst);
}

TEST(VertexCodec, HalfFloatUvKeepElevenSignificantBits)
{
    for (float x : {0.0f, 0.25f, 1.0f / 3.0f, 1.0f, 7.3f, 31.9f, 250.0f}) {
        uint16_t e[2];
        encodeUv({x, x}, e);
        EXPECT_LE(std::fabs(decodeUv(e).x - x), std::fabs(x) * 0x1p-11f + 1e-7f) << x;
    }
}

TEST(VertexCodec, HalfFloatsRoundToTheNearest)
{
    // Every finite half survives the round trip; any float lands within half a half-ulp.
    for (uint32_t h = 0; h < 0x10000u; ++h) {
        if ((h & 0x7c00u) == 0x7c00u)
            continue; // infinities and NaNs
        EXPECT_EQ(toHalf(glm::unpackHalf1x16(uint16_t(h))), h) << h;
    }
    Pcg32 rng(3);
    for (int i = 0; i < 100000; ++i) {
        const float x = rng.uniform(-3000.0f, 3000.0f) * std::pow(2.0f, -rng.uniform(0.0f, 20.0f));
        const float back = glm::unpackHalf1x16(toHalf(x));
        const float ulp = std::fmax(std::ldexp(1.0f, std::ilogb(std::fabs(x)) - 10), 0x1p-24f);
        ASSERT_LE(std::fabs(back - x), 0.5f * ulp) << x;
    }
    EXPECT_EQ(toHalf(1e6f), 0x7c00u);
    EXPECT_EQ(toHalf(-1e6f), 0xfc00u);
}

TEST(VertexCodec, AGrownTreesBarkIsWithinAFifthOfAMillimetre)
{
    // The mesher's float positions against the stored ones, on a 9 m two-volume tree.
    TreeResult r;
    TreeBuilder().build(growth::testing::twoVolumeTree(11), r);
    BarkMesher mesher;
    BarkMesh mesh;
    mesher.mesh(r.skeleton, BarkMeshOptions{}, mesh);
    ASSERT_EQ(mesher.floatPositions().size(), mesh.vertices.size());
    float worst = 0;
    for (size_t i = 0; i < mesh.vertices.size(); ++i)
        worst = std::fmax(worst, glm::length(mesh.position(i) - mesher.floatPositions()[i]));
    const glm::vec3 e = mesh.box.extent;
    EXPECT_LE(worst, 0.5f * glm::length(e) / 65535.0f + 1e-5f);
    EXPECT_LT(worst * 1000.0f, 0.2f);
    std::printf("bark positions in a %.1f x %.1f x %.1f m box: at most %.3f mm off\n", e.x, e.y, e.z, worst * 1000.0f);
}

namespace {

// The rotation angle between two unit quaternions (q and -q are the same rotation).
float rotationDegrees(glm::vec4 a, glm::vec4 b)
{
    const float d = std::fabs(glm::dot(glm::normalize(a), glm::normalize(b)));
    return 2.0f * std::acos(std::fmin(d, 1.0f)) * kDegrees;
}

} // namespace

TEST(VertexCodec, QuaternionsInThirtyTwoBitsAreWithinAQuarterOfADegree)
{
    Pcg32 rng(21);
    float worst = 0, worstNorm = 0;
    auto check = [&](glm::vec4 q) {
        const glm::vec4 d = decodeQuaternion(encodeQuaternion(q));
        worstNorm = std::fmax(worstNorm, std::fabs(glm::length(d) - 1.0f));
        worst = std::fmax(worst, rotationDegrees(q, d));
    };
    // The axes, both signs (the largest component's sign is dropped), and ties between components.
    for (int i = 0; i < 4; ++i)
        for (float s : {1.0f, -1.0f}) {
            glm::vec4 q(0);
            q[i] = s;
            check(q);
        }
    check(glm::vec4(0.5f));
    check(glm::normalize(glm::vec4(1, -1, 0, 0)));
    for (int i = 0; i < 100000; ++i) {
        glm::vec4 q(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        if (glm::length(q) > 1e-3f)
            check(glm::normalize(q));
    }
    EXPECT_LT(worst, 0.25f);
    EXPECT_LT(worstNorm, 2e-3f);
    std::printf("smallest-three quaternions in 32 bits: at most %.4f degrees off, |q| within %.5f of 1\n", worst,
                worstNorm);
}

TEST(VertexCodec, AGrownTreesLeavesAreWithinAFifthOfAMillimetreAndAQuarterDegree)
{
    // The placed leaves against the stored ones, on the 9 m two-volume tree.
    const TreeSpec spec = growth::testing::twoVolumeTree(11);
    TreeResult r;
    TreeBuilder().build(spec, r);
    std::vector<Leaf> placed;
    placeLeaves(r.skeleton, spec, placed);
    ASSERT_EQ(placed.size(), r.leaves.size());
    ASSERT_GT(placed.size(), 1000u);
    float worstPosition = 0, worstSize = 0, worstTurn = 0;
    for (size_t i = 0; i < placed.size(); ++i) {
        const Leaf l = unpackLeaf(r.leaves[i], r.leafBox);
        worstPosition = std::fmax(worstPosition, glm::length(l.position - placed[i].position));
        worstSize = std::fmax(worstSize, std::fabs(l.size - placed[i].size) / placed[i].size);
        worstTurn = std::fmax(worstTurn, rotationDegrees(l.orientation, placed[i].orientation));
        ASSERT_EQ(l.color, placed[i].color);
    }
    const glm::vec3 e = r.leafBox.extent;
    EXPECT_LE(worstPosition, 0.5f * glm::length(e) / 65535.0f + 1e-5f);
    EXPECT_LT(worstPosition * 1000.0f, 0.2f);
    EXPECT_LE(worstSize, 1.0f / 2048.0f);
    EXPECT_LT(worstTurn, 0.25f);
    std::printf("%zu leaves in a %.1f x %.1f x %.1f m box: positions at most %.3f mm off, sizes %.5f of "
                "theirs, orientations %.4f degrees\n",
                placed.size(), e.x, e.y, e.z, worstPosition * 1000.0f, worstSize, worstTurn);
}

TEST(VertexCodec, LeavesQuantizedAgainInAWiderBoxMoveAtMostAStep)
{
    std::vector<Leaf> leaves;
    Pcg32 rng(4);
    for (int i = 0; i < 1000; ++i)
        leaves.push_back({{rng.uniform(-1, 2), rng.uniform(3, 9), rng.uniform(0, 1)}, 0.1f, {0, 0, 0, 1}, 0xff00ff00u});
    std::vector<LeafInstance> packed;
    const VertexBox box = packLeaves(leaves, packed);
    const VertexBox wider = boxOf({-4, 0, -2}, {5, 12, 3});
    reboxLeaves(packed, box, wider);
    const float step = glm::length(wider.extent) / 65535.0f;
    for (size_t i = 0; i < leaves.size(); ++i)
        ASSERT_LE(glm::length(unpackLeaf(packed[i], wider).position - leaves[i].position), step);
}
