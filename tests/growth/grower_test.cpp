#include "growth/grower.h"

#include "test_trees.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

using namespace growth;
using growth::testing::independentTree;
using growth::testing::independentVolume;
using growth::testing::oneVolumeTree;
using growth::testing::twoVolumeTree;

namespace {

// The stack a trunk grows through: its first volume and every stacked volume above it.
std::vector<int> stackOf(const TreeSpec& spec, int root)
{
    std::vector<int> stack = {root};
    for (bool found = true; found;) {
        found = false;
        for (size_t i = 0; i < spec.volumes.size(); ++i)
            if (spec.volumes[i].kind == VolumeKind::Stacked && spec.volumes[i].parent == stack.back()) {
                stack.push_back(int(i));
                found = true;
                break;
            }
    }
    return stack;
}

void expectNodesInsideTheirVolumes(const TreeSpec& original)
{
    TreeGrower grower;
    grower.reset(original);
    const Skeleton& sk = grower.grow();
    const TreeSpec& spec = grower.spec(); // independent volumes snapped onto their hosts
    ASSERT_GT(sk.branches.size(), 10u);
    for (const Branch& b : sk.branches) {
        std::vector<int> owners = b.trunk ? stackOf(spec, b.volume) : std::vector<int>{b.volume};
        // The first node is the attach point on the parent; every node grown after it is the
        // branch's own.
        for (const Node* n = sk.begin(b) + 1; n < sk.end(b); ++n) {
            bool inside = false;
            for (int v : owners)
                inside = inside || contains(spec.volumes[size_t(v)], n->position, 1e-3f);
            ASSERT_TRUE(inside) << "branch of volume " << b.volume << " at (" << n->position.x << ", "
                                << n->position.y << ", " << n->position.z << ")";
        }
    }
}

} // namespace

TEST(Grower, EveryNodeLiesInsideItsVolume)
{
    for (uint64_t seed : {1u, 2u, 3u}) {
        expectNodesInsideTheirVolumes(oneVolumeTree(seed));
        expectNodesInsideTheirVolumes(twoVolumeTree(seed));
        expectNodesInsideTheirVolumes(independentTree(seed));
    }
}

TEST(Grower, TrunkOfATwoVolumeStackReachesTheTopVolume)
{
    for (uint64_t seed : {1u, 2u, 3u, 4u}) {
        TreeSpec spec = twoVolumeTree(seed);
        Skeleton sk = growSkeleton(spec);
        const Branch& trunk = sk.branches[0];
        glm::vec3 tip = (sk.end(trunk) - 1)->position;
        AxialCoords c = axialCoords(spec.volumes[1], tip);
        EXPECT_GT(c.s, 0.8f) << "seed " << seed;
        EXPECT_LT(glm::length(tip - spec.volumes[1].ct), 0.15f * spec.volumes[1].height) << "seed " << seed;
    }
}

TEST(Grower, StoppingAfterKStepsGivesAPrefixOfTheFullGrowth)
{
    TreeSpec spec = independentTree(11);
    Skeleton full = growSkeleton(spec);
    for (int k : {1, 3, 8, 15, 30}) {
        Skeleton part = growSkeleton(spec, k);
        EXPECT_EQ(part.steps, k);
        ASSERT_LE(part.branches.size(), full.branches.size());
        ASSERT_LT(part.branches.size(), full.branches.size()) << "k = " << k << " should be part-grown";
        for (size_t b = 0; b < part.branches.size(); ++b) {
            const Branch& pb = part.branches[b];
            const Branch& fb = full.branches[b];
            ASSERT_EQ(pb.parent, fb.parent);
            ASSERT_EQ(pb.volume, fb.volume);
            ASSERT_LE(pb.nodeCount, fb.nodeCount);
            for (uint32_t j = 0; j < pb.nodeCount; ++j)
                ASSERT_EQ(part.begin(pb)[j].position, full.begin(fb)[j].position);
        }
    }
}

TEST(Grower, TheBranchBudgetStopsGrowthDeterministically)
{
    TreeSpec spec = oneVolumeTree(5);
    spec.branchBudget = 50;
    Skeleton a = growSkeleton(spec);
    Skeleton b = growSkeleton(spec);
    EXPECT_TRUE(a.budgetReached);
    EXPECT_EQ(a.branches.size(), 50u);
    ASSERT_EQ(a.nodes.size(), b.nodes.size());
    for (size_t i = 0; i < a.nodes.size(); ++i)
        ASSERT_EQ(a.nodes[i].position, b.nodes[i].position);
    EXPECT_FALSE(growSkeleton(oneVolumeTree(5)).budgetReached);
}

TEST(Grower, TrunkPutsOutFirstBudsInEachVolume)
{
    TreeSpec spec = twoVolumeTree(3);
    spec.volumes[0].params.firstBuds = {4, 4};
    spec.volumes[1].params.firstBuds = {9, 9};
    Skeleton sk = growSkeleton(spec);
    int children = 0;
    for (const Branch& b : sk.branches)
        children += b.parent == 0 ? 1 : 0;
    EXPECT_EQ(children, 13);
}

TEST(Grower, IndependentVolumeSproutsASubTrunkWithItsOwnParameters)
{
    TreeSpec spec = independentTree(4);
    TreeGrower grower;
    grower.reset(spec);
    const Skeleton& sk = grower.grow();
    const Volume& side = grower.spec().volumes[1];
    int subTrunk = -1;
    for (size_t b = 0; b < sk.branches.size(); ++b)
        if (sk.branches[b].trunk && sk.branches[b].volume == 1)
            subTrunk = int(b);
    ASSERT_GE(subTrunk, 0);
    const Branch& st = sk.branches[size_t(subTrunk)];
    EXPECT_EQ(st.parent, 0);
    EXPECT_EQ(st.order, 1);
    // It starts on the main trunk at the attach height and grows along its own axis, most of h.
    glm::vec3 base = sk.begin(st)->position;
    EXPECT_NEAR(base.y, 4.0f, 0.3f);
    EXPECT_LT(std::abs(base.x), 0.3f);
    glm::vec3 tip = (sk.end(st) - 1)->position;
    EXPECT_GT(glm::dot(tip - base, side.axis), 0.7f * side.height);
    // Its children follow that volume's firstBuds (5), and they and their subtrees stay in it.
    int children = 0;
    for (const Branch& b : sk.branches)
        if (b.parent == subTrunk) {
            ++children;
            EXPECT_EQ(b.volume, 1);
        }
    EXPECT_EQ(children, 5);
}

TEST(Grower, OverlappingVolumesGrowSubTrees)
{
    // A second volume overlapping the crown: trunk buds inside it take it (last in document order),
    // and their children inherit it (parent priority).
    TreeSpec spec = oneVolumeTree(6);
    Volume overlap = independentVolume({0, 5, 0}, {3, 8, 0}, 3, 3, {0, 5, 0});
    overlap.params.secondBuds = {2, 2};
    spec.volumes.push_back(overlap);
    Skeleton sk = growSkeleton(spec);
    int owned = 0, full = 0;
    for (size_t b = 0; b < sk.branches.size(); ++b) {
        const Branch& br = sk.branches[b];
        if (br.parent == 0 && !br.trunk && br.volume == 1) {
            ++owned;
            EXPECT_LE(br.childCount, 2u) << "the sub-tree uses its own volume's secondBuds";
            full += br.childCount == 2u ? 1 : 0;
        }
        if (br.parent > 0 && sk.branches[size_t(br.parent)].volume == 1 && !sk.branches[size_t(br.parent)].trunk) {
            EXPECT_EQ(br.volume, 1);
        }
    }
    EXPECT_GT(owned, 0);
    EXPECT_GT(full, 0);
}

TEST(Grower, PipeModelRadiiTaperFromTheTrunkBase)
{
    TreeSpec spec = oneVolumeTree(2);
    Skeleton sk = growSkeleton(spec);
    EXPECT_FLOAT_EQ(sk.trunkBaseRadius, sk.nodes[0].radius); // tests/growth/pipe_model_test.cpp has the rule
    for (const Branch& b : sk.branches)
        for (const Node* n = sk.begin(b) + 1; n < sk.end(b); ++n)
            ASSERT_LE(n->radius, (n - 1)->radius + 1e-6f);
    for (const Branch& b : sk.branches) {
        if (b.parent >= 0) {
            ASSERT_LE(sk.begin(b)->radius, sk.nodes[sk.branches[size_t(b.parent)].firstNode + b.attachNode].radius);
        }
    }
}
