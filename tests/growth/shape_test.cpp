// The crown takes its volume's shape, and each knob moves it the way the paper says.
#include "growth/grower.h"
#include "growth/tree_builder.h"

#include "test_trees.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace growth;
using growth::testing::oneVolumeTree;

namespace {

// Calls visit(spec, skeleton) for the tree of `spec` grown with seeds 1 to 4.
template <class Visit>
void forEachSeed(TreeSpec spec, Visit visit)
{
    for (uint64_t seed = 1; seed <= 4; ++seed) {
        spec.seed = seed;
        visit(spec, growSkeleton(spec));
    }
}

// Mean elevation (radians above horizontal) of every branch internode below the trunks, over seeds.
float meanElevation(const TreeSpec& spec)
{
    double sum = 0;
    size_t count = 0;
    forEachSeed(spec, [&](const TreeSpec&, const Skeleton& sk) {
        for (const Branch& b : sk.branches) {
            if (b.trunk)
                continue;
            for (const Node* n = sk.begin(b) + 1; n < sk.end(b); ++n) {
                glm::vec3 d = glm::normalize(n->position - (n - 1)->position);
                sum += std::asin(d.y);
                ++count;
            }
        }
    });
    return float(sum / double(count));
}

// How far the trunk's children attached in the top third of the volume reach from the axis (their tips'
// mean distance), over seeds: what a wider top must widen.
float topBranchReach(const TreeSpec& spec)
{
    double sum = 0;
    int count = 0;
    forEachSeed(spec, [&](const TreeSpec& s, const Skeleton& sk) {
        for (const Branch& b : sk.branches)
            if (b.parent == 0 && sk.begin(b)->position.y > s.volumes[0].height * 0.66f) {
                sum += axialCoords(s.volumes[0], (sk.end(b) - 1)->position).radial;
                ++count;
            }
    });
    return float(sum / count);
}

size_t terminalBranches(const Skeleton& sk)
{
    size_t n = 0;
    for (const Branch& b : sk.branches)
        n += (b.childCount == 0 && b.level > 0 && b.nodeCount >= 2) ? 1 : 0;
    return n;
}

} // namespace

TEST(Shape, CrownReachesTheWallAtSeveralHeights)
{
    TreeSpec spec = oneVolumeTree(3);
    const Volume& v = spec.volumes[0];
    Skeleton sk = growSkeleton(spec);
    // Bands of the axis from crownStart + 0.1 up to 0.9: the crown reaches within 25% of R(s).
    for (float s0 : {0.35f, 0.5f, 0.65f, 0.8f}) {
        float reach = 0;
        for (const Node& n : sk.nodes) {
            if (n.radius <= 0)
                continue;
            AxialCoords c = axialCoords(v, n.position);
            if (c.s >= s0 && c.s < s0 + 0.1f)
                reach = std::max(reach, c.radial / radiusAt(v, c.s));
        }
        EXPECT_GT(reach, 0.75f) << "band s = " << s0;
    }
}

TEST(Shape, WideningTheTopLengthensTheTopBranches)
{
    TreeSpec narrow = oneVolumeTree();
    TreeSpec wide = oneVolumeTree();
    wide.volumes[0] = makeVolume({0, 0, 0}, {0, 10, 0}, 8, 7);
    EXPECT_GT(topBranchReach(wide), 1.3f * topBranchReach(narrow));
    // The target lengths (Algorithm 1's l1 from the wall) grow with the top too.
    Skeleton a = growSkeleton(narrow), b = growSkeleton(wide);
    float la = 0, lb = 0;
    for (const Branch& br : a.branches)
        la = br.parent == 0 && br.level == 1 ? std::max(la, br.length) : la;
    for (const Branch& br : b.branches)
        lb = br.parent == 0 && br.level == 1 ? std::max(lb, br.length) : lb;
    EXPECT_GT(lb, la);
}

TEST(Shape, GravitropismAloneRaisesBranchesAndNegativeMakesThemDroop)
{
    TreeSpec spec = oneVolumeTree();
    spec.volumes[0].params.phototropism = 0;
    spec.volumes[0].params.gravitropism = -0.6f;
    float droop = meanElevation(spec);
    spec.volumes[0].params.gravitropism = 0;
    float neutral = meanElevation(spec);
    spec.volumes[0].params.gravitropism = 0.6f;
    float rise = meanElevation(spec);
    EXPECT_LT(droop, neutral - 0.05f);
    EXPECT_GT(rise, neutral + 0.05f);
}

TEST(Shape, PhototropismAloneBendsBranchesTowardTheLight)
{
    TreeSpec spec = oneVolumeTree();
    spec.volumes[0].params.gravitropism = 0;
    spec.volumes[0].params.phototropism = 0;
    float none = meanElevation(spec);
    spec.volumes[0].params.phototropism = 0.8f;
    float lit = meanElevation(spec);
    EXPECT_GT(lit, none + 0.05f);

    // A light low in the +x sky pulls the branches' mean direction toward +x.
    spec.lightDirection = glm::normalize(glm::vec3(1, 0.2f, 0));
    Skeleton sk = growSkeleton(spec);
    glm::vec3 mean(0);
    for (const Branch& b : sk.branches)
        if (!b.trunk)
            mean += (sk.end(b) - 1)->position - sk.begin(b)->position;
    EXPECT_GT(mean.x, 0.2f * glm::length(mean));
}

TEST(Shape, ADefaultTreeHasAFewHundredBranchesAndThousandsOfLeaves)
{
    const TreeSpec spec = oneVolumeTree(1);
    const Volume& v = spec.volumes[0];
    const LeafParams& lp = v.params.leaves;
    TreeResult tree;
    TreeBuilder().build(spec, tree);
    EXPECT_GT(tree.skeleton.branches.size(), 150u);
    EXPECT_LT(tree.skeleton.branches.size(), 1500u);

    // About kLeafGain * perBranch leaves per terminal branch (growth/leaves.h): thousands of them.
    EXPECT_NEAR(double(tree.leaves.size()) / double(lp.perBranch * terminalBranches(tree.skeleton)), kLeafGain, 0.1);
    EXPECT_GE(tree.leaves.size(), 2000u);
    EXPECT_LT(tree.leaves.size(), 20000u);

    // They hang in the crown: inside the volume (but for the last internodes' overshoot) and above the
    // bare trunk, spread over its height, each with the volume's size give or take 32% (1.2 to 0.8
    // toward the tips, +-10%).
    size_t outside = 0;
    float lowest = v.height, highest = 0;
    for (const LeafInstance& packed : tree.leaves) {
        const Leaf leaf = unpackLeaf(packed, tree.leafBox);
        ASSERT_TRUE(contains(v, leaf.position, 1.0f)) << "a leaf far outside its volume";
        outside += contains(v, leaf.position, 0.1f) ? 0 : 1;
        AxialCoords c = axialCoords(v, leaf.position);
        lowest = std::min(lowest, c.s * v.height);
        highest = std::max(highest, c.s * v.height);
        ASSERT_GE(leaf.size, 0.72f * lp.size * (1 - 1e-3f)); // half floats: 11 significant bits
        ASSERT_LE(leaf.size, 1.32f * lp.size * (1 + 1e-3f));
        for (int k = 0; k < 3; ++k) {
            ASSERT_GE(leaf.position[k], tree.boundsMin[k]);
            ASSERT_LE(leaf.position[k], tree.boundsMax[k]);
        }
    }
    EXPECT_LT(outside, tree.leaves.size() / 20) << "most leaves lie within 10 cm of the volume";
    EXPECT_GT(lowest, v.params.crownStart * v.height * 0.8f) << "no leaves on the bare trunk";
    EXPECT_GT(highest - lowest, 0.5f * v.height) << "leaves fill the crown's height";
}
