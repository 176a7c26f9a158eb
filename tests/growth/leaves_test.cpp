#include "growth/leaves.h"
#include "growth/grower.h"

#include "test_trees.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace growth;
using growth::testing::oneVolumeTree;

namespace {

size_t terminalBranches(const Skeleton& sk)
{
    size_t terminal = 0;
    for (const Branch& b : sk.branches)
        terminal += (b.childCount == 0 && b.level > 0 && b.nodeCount >= 2) ? 1 : 0;
    return terminal;
}

// Distance from p to branch b's polyline.
float distanceTo(const Skeleton& sk, const Branch& b, glm::vec3 p)
{
    float d = INFINITY;
    for (const Node* n = sk.begin(b); n + 1 < sk.end(b); ++n) {
        const glm::vec3 ab = n[1].position - n[0].position;
        const float t = std::clamp(glm::dot(p - n[0].position, ab) / std::max(glm::dot(ab, ab), 1e-12f), 0.0f, 1.0f);
        d = std::min(d, glm::length(p - (n[0].position + t * ab)));
    }
    return d;
}

// A hand-made tree: a trunk up +y and one 2 m branch along +x, in one volume.
TreeSpec oneBranchSpec(LeafParams leaves)
{
    TreeSpec spec = oneVolumeTree(1);
    spec.volumes[0].params.leaves = leaves;
    return spec;
}

Skeleton oneBranchSkeleton()
{
    Skeleton sk;
    Branch trunk;
    trunk.trunk = true;
    trunk.nodeCount = trunk.maxNodes = 2;
    trunk.childCount = 1;
    sk.nodes.push_back({{0, 0, 0}, {1, 0, 0}, 0.0f, 0.1f});
    sk.nodes.push_back({{0, 5, 0}, {1, 0, 0}, 5.0f, 0.1f});
    Branch branch;
    branch.parent = 0;
    branch.level = branch.order = 1;
    branch.firstNode = 2;
    branch.nodeCount = branch.maxNodes = 9;
    branch.length = 2;
    branch.seed = 99;
    for (int j = 0; j < 9; ++j)
        sk.nodes.push_back({{0.25f * float(j), 3, 0}, {0, 1, 0}, 0.25f * float(j), 0.01f});
    sk.branches = {trunk, branch};
    return sk;
}

} // namespace

TEST(Leaves, TheLastTwoOrdersCarryLeavesNotOnlyTheTips)
{
    TreeSpec spec = oneVolumeTree(2);
    Skeleton sk = growSkeleton(spec);
    std::vector<Leaf> leaves;
    placeLeaves(sk, spec, leaves);
    size_t onInner = 0;
    for (const Leaf& l : leaves) {
        bool onTerminal = false, onParent = false;
        for (const Branch& b : sk.branches) {
            if (b.nodeCount < 2 || b.level == 0 || distanceTo(sk, b, l.position) > 1e-4f)
                continue;
            onTerminal = onTerminal || b.childCount == 0;
            onParent = onParent || b.childCount > 0;
        }
        ASSERT_TRUE(onTerminal || onParent) << "every leaf sits on a branch";
        onInner += !onTerminal && onParent ? 1 : 0;
    }
    EXPECT_GT(onInner, leaves.size() / 10) << "branches with children carry leaves too";
    for (const Leaf& l : leaves)
        ASSERT_GT(distanceTo(sk, sk.branches[0], l.position), 1e-3f) << "none on the trunk";
}

TEST(Leaves, TheCountScalesWithPerBranch)
{
    for (int perBranch : {4, 8, 16}) {
        TreeSpec spec = oneVolumeTree(2);
        spec.volumes[0].params.leaves.perBranch = perBranch;
        Skeleton sk = growSkeleton(spec);
        std::vector<Leaf> leaves;
        placeLeaves(sk, spec, leaves);
        const double perTerminal = double(leaves.size()) / double(terminalBranches(sk));
        EXPECT_NEAR(perTerminal / perBranch, kLeafGain, 0.15) << perBranch;
    }
    TreeSpec none = oneVolumeTree(2);
    none.volumes[0].params.leaves.perBranch = 0;
    std::vector<Leaf> leaves;
    placeLeaves(growSkeleton(none), none, leaves);
    EXPECT_TRUE(leaves.empty());
}

TEST(Leaves, SizesShrinkTowardTheTip)
{
    LeafParams lp;
    lp.perBranch = 40;
    lp.size = 0.1f;
    const TreeSpec spec = oneBranchSpec(lp);
    std::vector<Leaf> leaves;
    placeLeaves(oneBranchSkeleton(), spec, leaves);
    ASSERT_NEAR(double(leaves.size()), kLeafGain * 40, 2.0);
    double inner = 0, outer = 0;
    int innerCount = 0, outerCount = 0;
    for (const Leaf& l : leaves) {
        ASSERT_NEAR(l.position.y, 3.0f, 1e-5f);
        ASSERT_GE(l.position.x, 0.1f * 2.0f - 1e-4f) << "the leafy part is the outer 90%";
        ASSERT_GE(l.size, 0.1f * 0.8f * 0.9f - 1e-6f);
        ASSERT_LE(l.size, 0.1f * 1.2f * 1.1f + 1e-6f);
        (l.position.x < 1.1f ? inner : outer) += l.size;
        (l.position.x < 1.1f ? innerCount : outerCount) += 1;
    }
    ASSERT_GT(innerCount, 5);
    ASSERT_GT(outerCount, 5);
    EXPECT_GT(inner / innerCount, 1.1 * outer / outerCount);
}

TEST(Leaves, OppositeLeavesComeInPairsTurnedByTheDivergence)
{
    LeafParams lp;
    lp.perBranch = 20;
    lp.perNode = 2;
    lp.divergence = 3.14159265f / 2; // decussate
    const TreeSpec spec = oneBranchSpec(lp);
    std::vector<Leaf> leaves;
    placeLeaves(oneBranchSkeleton(), spec, leaves);
    ASSERT_EQ(leaves.size() % 2, 0u);
    ASSERT_GE(leaves.size(), 20u);
    auto stalk = [](const Leaf& l) {
        glm::quat q(l.orientation.w, l.orientation.x, l.orientation.y, l.orientation.z);
        glm::vec3 y = q * glm::vec3(0, 1, 0);
        return glm::normalize(glm::vec2(y.y, y.z)); // around the branch (+x)
    };
    for (size_t i = 0; i < leaves.size(); i += 2) {
        ASSERT_EQ(leaves[i].position, leaves[i + 1].position) << "a pair shares its node";
        // The two stalks leave on opposite sides (the pull toward the light bends both a little).
        ASSERT_LT(glm::dot(stalk(leaves[i]), stalk(leaves[i + 1])), -0.2f);
    }
}

TEST(Leaves, EachLeafCarriesItsOwnVariationValue)
{
    TreeSpec spec = oneVolumeTree(4);
    Skeleton sk = growSkeleton(spec);
    std::vector<Leaf> a, b;
    placeLeaves(sk, spec, a);
    placeLeaves(sk, spec, b);
    ASSERT_EQ(a.size(), b.size());
    uint32_t lo = 255, hi = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].color, b[i].color) << "deterministic";
        lo = std::min(lo, a[i].color >> 24);
        hi = std::max(hi, a[i].color >> 24);
    }
    EXPECT_LT(lo, 20u);
    EXPECT_GT(hi, 235u);
}

TEST(Leaves, OrientationsAreUnitAndTiltTheStalkFromTheBranch)
{
    TreeSpec spec = oneVolumeTree(4);
    Skeleton sk = growSkeleton(spec);
    std::vector<Leaf> leaves;
    placeLeaves(sk, spec, leaves);
    ASSERT_FALSE(leaves.empty());
    size_t upward = 0;
    for (const Leaf& l : leaves) {
        glm::quat q(l.orientation.w, l.orientation.x, l.orientation.y, l.orientation.z);
        ASSERT_NEAR(glm::length(l.orientation), 1.0f, 1e-4f);
        glm::vec3 y = q * glm::vec3(0, 1, 0);
        glm::vec3 z = q * glm::vec3(0, 0, 1);
        ASSERT_NEAR(glm::dot(y, z), 0.0f, 1e-4f);
        upward += z.y > 0 ? 1 : 0; // the blade turns to the light, up and out of the crown
        ASSERT_TRUE(std::isfinite(l.position.x) && std::isfinite(l.position.y) && std::isfinite(l.position.z));
        ASSERT_GT(l.size, 0.0f);
    }
    EXPECT_GT(upward, leaves.size() * 85 / 100);
}

TEST(Leaves, ColourAndSizeComeFromTheVolume)
{
    TreeSpec spec = oneVolumeTree(4);
    spec.volumes[0].params.leaves.color = {1, 0, 0};
    spec.volumes[0].params.leaves.colorJitter = 0;
    spec.volumes[0].params.leaves.size = 0.5f;
    Skeleton sk = growSkeleton(spec);
    std::vector<Leaf> leaves;
    placeLeaves(sk, spec, leaves);
    ASSERT_FALSE(leaves.empty());
    bool innerDarker = false;
    for (const Leaf& l : leaves) {
        // Red at full brightness on the wall, down to 0.55 of it on the axis (baked occlusion).
        uint32_t red = l.color & 0xff;
        ASSERT_EQ(l.color & 0x00ffff00u, 0u) << "green and blue stay 0; the high byte is the variation";
        ASSERT_GE(red, uint32_t(0.55f * 255.0f) - 1);
        innerDarker = innerDarker || red < 200;
        ASSERT_GE(l.size, 0.5f * 0.8f * 0.9f - 1e-6f); // 1.2 to 0.8 toward the tip, +-10%
        ASSERT_LE(l.size, 0.5f * 1.2f * 1.1f + 1e-6f);
    }
    EXPECT_TRUE(innerDarker);
}
