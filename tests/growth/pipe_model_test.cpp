// The pipe model's radii (growth/pipe_model.h) and the bark mesher's root flare and branch collars.
#include "growth/bark_mesher.h"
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
using growth::testing::twoVolumeTree;

namespace {

// Per node: the summed r^e of the children attached there.
std::vector<double> childAreas(const Skeleton& sk, double e)
{
    std::vector<double> area(sk.nodes.size(), 0.0);
    for (const Branch& b : sk.branches)
        if (b.parent >= 0)
            area[sk.branches[size_t(b.parent)].firstNode + b.attachNode] += std::pow(double(sk.begin(b)->radius), e);
    return area;
}

} // namespace

TEST(PipeModel, ExponentRuleHoldsAtEveryNode)
{
    for (float e : {2.0f, 2.3f, 3.0f}) {
        TreeSpec spec = oneVolumeTree(5);
        spec.volumes[0].params.form.pipeExponent = e;
        const Skeleton sk = growSkeleton(spec);
        const double twig = std::pow(double(spec.volumes[0].params.form.twigRadius), double(e));
        const std::vector<double> area = childAreas(sk, e);
        int forks = 0;
        for (const Branch& b : sk.branches) {
            const Node* n = sk.begin(b);
            for (uint32_t j = 0; j + 1 < b.nodeCount; ++j) {
                // r_j^e = r_(j+1)^e + children's r^e + a twig's share per 25 cm of the internode.
                const double share = twig * double(n[j + 1].arc - n[j].arc) / 0.25;
                const double expected = std::pow(double(n[j + 1].radius), double(e)) + area[b.firstNode + j] + share;
                ASSERT_NEAR(std::pow(double(n[j].radius), double(e)) / expected, 1.0, 1e-3) << "exponent " << e;
                forks += area[b.firstNode + j] > 0 ? 1 : 0;
            }
        }
        EXPECT_GT(forks, 50);
        EXPECT_FLOAT_EQ(sk.trunkBaseRadius, sk.nodes[0].radius);
    }
}

TEST(PipeModel, RadiiDecreaseTowardTheTipsWhereTwigsHaveTheTwigRadius)
{
    TreeSpec spec = twoVolumeTree(3);
    spec.volumes[0].params.form.twigRadius = 0.005f;
    spec.volumes[1].params.form.twigRadius = 0.005f;
    const Skeleton sk = growSkeleton(spec);
    for (const Branch& b : sk.branches) {
        for (const Node* n = sk.begin(b) + 1; n < sk.end(b); ++n)
            ASSERT_LT(n->radius, (n - 1)->radius); // strictly: every internode tapers
        if (b.childCount == 0) {
            ASSERT_FLOAT_EQ((sk.end(b) - 1)->radius, 0.005f);
        }
        if (b.parent >= 0) {
            ASSERT_LE(sk.begin(b)->radius, sk.nodes[sk.branches[size_t(b.parent)].firstNode + b.attachNode].radius);
        }
    }
}

TEST(PipeModel, ALowerExponentMakesAThickerTrunk)
{
    TreeSpec thin = oneVolumeTree(4), thick = oneVolumeTree(4);
    thin.volumes[0].params.form.pipeExponent = 3.0f;
    thick.volumes[0].params.form.pipeExponent = 2.0f;
    const float a = growSkeleton(thin).nodes[0].radius, b = growSkeleton(thick).nodes[0].radius;
    EXPECT_GT(b, 2.0f * a);
    // A 10 m tree of the defaults carries its crown on a trunk more than 10 cm in radius.
    EXPECT_GT(growSkeleton(oneVolumeTree(4)).nodes[0].radius, 0.1f);
}

TEST(PipeModel, RootFlareWidensOnlyTheTrunksFoot)
{
    TreeSpec spec = oneVolumeTree(3);
    spec.volumes[0].params.firstBuds = {0, 0};
    spec.volumes[0].params.form.twigRadius = 0.05f;
    TreeResult flat, flared;
    spec.volumes[0].params.form.flare = 0;
    TreeBuilder().build(spec, flat);
    spec.volumes[0].params.form.flare = 0.6f;
    TreeBuilder().build(spec, flared);
    const float r0 = flared.skeleton.nodes[0].radius;
    ASSERT_EQ(flat.skeleton.nodes[0].radius, r0);
    // The first ring of each (the trunk is the only branch): 16 sides flat, at least 24 flared.
    const glm::vec3 foot = flared.skeleton.nodes[0].position;
    float footFlat = 0, footFlared = 0, footValley = INFINITY;
    for (int k = 0; k < 16; ++k)
        footFlat = std::max(footFlat, glm::length(flat.bark.position(size_t(k)) - foot));
    for (int k = 0; k < 24; ++k) {
        const float r = glm::length(flared.bark.position(size_t(k)) - foot);
        footFlared = std::max(footFlared, r);
        footValley = std::min(footValley, r);
    }
    EXPECT_NEAR(footFlat, r0, 2e-4f); // 1e-4 and the positions' quantization step
    EXPECT_GT(footFlared, 1.45f * r0) << "a buttress";
    EXPECT_LE(footFlared, 1.6f * r0 + 1e-4f);
    EXPECT_GT(footValley, 1.11f * r0) << "between buttresses";
    EXPECT_LT(footValley, 1.4f * r0);
    // Above the flare (at most 1 m high) the bark is no wider than the pipe radius.
    const Skeleton& sk = flared.skeleton;
    for (size_t i = 0; i < flared.bark.vertices.size(); ++i) {
        const glm::vec3 position = flared.bark.position(i);
        if (position.y < 1.05f)
            continue;
        float d = INFINITY;
        for (size_t j = 0; j + 1 < sk.nodes.size(); ++j) {
            const glm::vec3 a = sk.nodes[j].position, ab = sk.nodes[j + 1].position - a;
            const float t = std::clamp(glm::dot(position - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
            d = std::min(d, glm::length(position - (a + t * ab)));
        }
        ASSERT_LE(d, 1.02f * r0);
    }
    EXPECT_GT(flared.bark.vertices.size(), flat.bark.vertices.size()) << "the flare has rings of its own";
}

TEST(PipeModel, BranchesSwellIntoACollarWhereTheyLeaveTheirParent)
{
    // A hand-made trunk along +y (radius 0.1) with one branch along +x (radius 0.03) at its foot.
    Skeleton sk;
    sk.nodes = {{{0, 0, 0}, {1, 0, 0}, 0.0f, 0.1f}, {{0, 2, 0}, {1, 0, 0}, 2.0f, 0.1f},
                {{0, 0, 0}, {0, 1, 0}, 0.0f, 0.03f}, {{1, 0, 0}, {0, 1, 0}, 1.0f, 0.03f}};
    Branch trunk;
    trunk.trunk = true;
    trunk.nodeCount = trunk.maxNodes = 2;
    Branch branch;
    branch.parent = 0;
    branch.level = branch.order = 1;
    branch.firstNode = 2;
    branch.nodeCount = branch.maxNodes = 2;
    sk.branches = {trunk, branch};
    BarkMesh mesh;
    BarkMesher().mesh(sk, {}, mesh);
    // The branch's vertices follow the trunk's: 2 rings of 16 sides (17 vertices each) and a tip.
    const size_t first = 2 * 17 + 1;
    float atBase = 0, nearExit = 0, beyond = 0;
    for (size_t i = first; i < mesh.vertices.size(); ++i) {
        const glm::vec3 p = mesh.position(i);
        const float r = std::hypot(p.y, p.z), x = p.x;
        if (x < 1e-4f)
            atBase = std::max(atBase, r);
        else if (std::fabs(x - 0.11f) < 1e-3f)
            nearExit = std::max(nearExit, r);
        else if (x > 0.5f && x < 1.01f)
            beyond = std::max(beyond, r);
    }
    EXPECT_NEAR(atBase, 1.3f * 0.03f, 1e-4f);
    EXPECT_NEAR(nearExit, 1.3f * 0.03f, 1e-4f) << "full until it leaves the trunk's bark";
    EXPECT_NEAR(beyond, 0.03f, 1e-4f);
}
