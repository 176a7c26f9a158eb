// Conifer habit (growth/branch_form.h): trunk branches in whorls, lower branches drooping.
#include "growth/branch_form.h"
#include "growth/grower.h"
#include "growth/tree_builder.h"

#include "test_trees.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace growth;
using growth::testing::oneVolumeTree;

namespace {

constexpr float kPi = 3.14159265358979f;

// A conifer-like volume: tall and narrow, 24 trunk branches.
TreeSpec coniferSpec(int whorl, float droop)
{
    TreeSpec spec;
    spec.seed = 11;
    spec.volumes.push_back(makeVolume({0, 0, 0}, {0, 12, 0}, 5, 0.3f));
    VolumeParams& p = spec.volumes[0].params;
    p.firstBuds = {24, 24};
    p.crownStart = 0.15f;
    p.branchAngleBottom = 1.6f;
    p.branchAngleTop = 1.0f;
    p.form.whorl = whorl;
    p.form.droop = droop;
    return spec;
}

} // namespace

TEST(Whorls, WithoutWhorlsTrunkBudsAreTheSpiralAsBefore)
{
    VolumeParams p;
    for (int k : {0, 1}) {
        p.form.whorl = k;
        const TrunkBud b = trunkBud(p, 3, 10, 0.25f, 1.5f);
        EXPECT_EQ(b.fraction, (3.0f + 0.25f) / 10.0f);
        EXPECT_EQ(b.azimuth, 1.5f);
    }
}

TEST(Whorls, BudsGatherIntoEvenlySpacedWhorlsWithEvenAzimuths)
{
    VolumeParams p;
    p.form.whorl = 4;
    const int count = 12; // three whorls
    float azimuth = 0.3f;
    std::vector<TrunkBud> buds;
    for (int i = 0; i < count; ++i) {
        if (i > 0)
            azimuth += p.phyllotaxis; // the grower's spiral, without jitter
        buds.push_back(trunkBud(p, i, count, 0.5f, azimuth));
    }
    for (int i = 0; i < count; ++i) {
        const int w = i / 4, m = i % 4;
        EXPECT_NEAR(buds[size_t(i)].fraction, (float(w) + 0.5f) / 3.0f, 1e-6f);
        const float expected = 0.3f + float(w * 4) * p.phyllotaxis + float(m) * kPi / 2.0f;
        EXPECT_NEAR(std::remainder(buds[size_t(i)].azimuth - expected, 2.0f * kPi), 0.0f, 1e-4f);
    }
}

TEST(Whorls, AConiferTrunkPutsOutItsBranchesInWhorls)
{
    const Skeleton sk = growSkeleton(coniferSpec(4, 0));
    std::vector<float> heights;
    for (const Branch& b : sk.branches)
        if (b.parent == 0)
            heights.push_back(b.attachArc);
    ASSERT_EQ(heights.size(), 24u);
    std::sort(heights.begin(), heights.end());
    // Six whorls: four branches within a few centimetres, whorls more than a metre apart.
    int whorls = 1;
    for (size_t i = 1; i < heights.size(); ++i) {
        const float gap = heights[i] - heights[i - 1];
        ASSERT_TRUE(gap < 0.25f || gap > 1.0f) << gap;
        whorls += gap > 1.0f ? 1 : 0;
    }
    EXPECT_EQ(whorls, 6);
}

TEST(Droop, LowerBranchesSagMoreAndCarryTheirChildren)
{
    const TreeSpec upright = coniferSpec(4, 0), drooping = coniferSpec(4, 0.5f);
    TreeResult a, b;
    TreeBuilder().build(upright, a);
    TreeBuilder().build(drooping, b);
    ASSERT_EQ(a.skeleton.branches.size(), b.skeleton.branches.size()) << "droop does not change growth";
    float lowSag = 0, highSag = 0;
    for (size_t i = 0; i < a.skeleton.branches.size(); ++i) {
        const Branch& br = a.skeleton.branches[i];
        if (br.nodeCount < 2)
            continue;
        const Node& ta = a.skeleton.begin(br)[br.nodeCount - 1];
        const Node& tb = b.skeleton.begin(br)[br.nodeCount - 1];
        ASSERT_EQ(ta.radius, tb.radius);
        const float sag = ta.position.y - tb.position.y;
        ASSERT_GE(sag, -1e-5f) << "nothing rises";
        if (br.trunk) {
            ASSERT_EQ(sag, 0.0f) << "the leader stays straight";
        } else if (br.parent == 0 && a.skeleton.begin(br)->position.y < 4.0f) {
            lowSag = std::max(lowSag, sag);
        } else if (br.parent == 0 && a.skeleton.begin(br)->position.y > 8.0f) {
            highSag = std::max(highSag, sag);
        }
        // Children start where their parent now passes.
        if (br.parent > 0) {
            const Branch& pb = b.skeleton.branches[size_t(br.parent)];
            const Node* pn = b.skeleton.begin(pb);
            float d = INFINITY;
            for (uint32_t j = 0; j + 1 < pb.nodeCount; ++j) {
                const glm::vec3 s = pn[j + 1].position - pn[j].position;
                const glm::vec3 p = b.skeleton.begin(br)->position;
                const float t = std::clamp(glm::dot(p - pn[j].position, s) / glm::dot(s, s), 0.0f, 1.0f);
                d = std::min(d, glm::length(p - (pn[j].position + t * s)));
            }
            ASSERT_LT(d, 0.05f);
        }
    }
    EXPECT_GT(lowSag, 0.3f);
    EXPECT_GT(lowSag, 2.0f * highSag);
}

TEST(Whorls, AWhorledTrunkGrowsAsAStraightLeader)
{
    auto widestWander = [](const TreeSpec& spec) {
        const Skeleton sk = growSkeleton(spec);
        float wander = 0;
        for (const Node* n = sk.begin(sk.branches[0]); n < sk.end(sk.branches[0]); ++n)
            wander = std::max(wander, axialCoords(spec.volumes[0], n->position).radial);
        return wander;
    };
    const float leader = widestWander(coniferSpec(4, 0)), spiral = widestWander(coniferSpec(0, 0));
    EXPECT_LT(leader, 0.1f);
    EXPECT_LT(leader, 0.5f * spiral);
}
