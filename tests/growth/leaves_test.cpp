#include "growth/leaves.h"
#include "growth/grower.h"

#include "test_trees.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace growth;
using growth::testing::oneVolumeTree;

TEST(Leaves, TerminalBranchesCarryPerBranchLeavesOnTheirOuterPart)
{
    TreeSpec spec = oneVolumeTree(2);
    spec.volumes[0].params.leaves.perBranch = 5;
    Skeleton sk = growSkeleton(spec);
    std::vector<LeafInstance> leaves;
    placeLeaves(sk, spec, leaves);
    size_t terminal = 0;
    for (const Branch& b : sk.branches)
        terminal += (b.childCount == 0 && b.level > 0 && b.nodeCount >= 2) ? 1 : 0;
    EXPECT_EQ(leaves.size(), 5 * terminal);
    EXPECT_GT(terminal, 50u);
}

TEST(Leaves, OrientationsAreUnitAndTiltTheStalkFromTheBranch)
{
    TreeSpec spec = oneVolumeTree(4);
    Skeleton sk = growSkeleton(spec);
    std::vector<LeafInstance> leaves;
    placeLeaves(sk, spec, leaves);
    ASSERT_FALSE(leaves.empty());
    for (const LeafInstance& l : leaves) {
        glm::quat q(l.orientation.w, l.orientation.x, l.orientation.y, l.orientation.z);
        ASSERT_NEAR(glm::length(l.orientation), 1.0f, 1e-4f);
        glm::vec3 y = q * glm::vec3(0, 1, 0);
        glm::vec3 z = q * glm::vec3(0, 0, 1);
        ASSERT_NEAR(glm::dot(y, z), 0.0f, 1e-4f);
        ASSERT_GE(z.y, -1e-4f) << "the blade faces up";
        ASSERT_TRUE(std::isfinite(l.position.x) && std::isfinite(l.position.y) && std::isfinite(l.position.z));
        ASSERT_GT(l.size, 0.0f);
        ASSERT_EQ(l.color >> 24, 255u);
    }
}

TEST(Leaves, ColourAndSizeComeFromTheVolume)
{
    TreeSpec spec = oneVolumeTree(4);
    spec.volumes[0].params.leaves.color = {1, 0, 0};
    spec.volumes[0].params.leaves.colorJitter = 0;
    spec.volumes[0].params.leaves.size = 0.5f;
    Skeleton sk = growSkeleton(spec);
    std::vector<LeafInstance> leaves;
    placeLeaves(sk, spec, leaves);
    ASSERT_FALSE(leaves.empty());
    bool innerDarker = false;
    for (const LeafInstance& l : leaves) {
        // Red at full brightness on the wall, down to 0.55 of it on the axis (baked occlusion).
        uint32_t red = l.color & 0xff;
        ASSERT_EQ(l.color & 0xffffff00u, 0xff000000u);
        ASSERT_GE(red, uint32_t(0.55f * 255.0f) - 1);
        innerDarker = innerDarker || red < 200;
        ASSERT_GE(l.size, 0.4f - 1e-6f);
        ASSERT_LE(l.size, 0.6f + 1e-6f);
    }
    EXPECT_TRUE(innerDarker);
}
