// Level-of-detail geometry (engine/lod.h) on a grown tree: simplified bark levels and leaf helpers.
// No device needed, so these also run under the sanitizers.
#include "engine/lod.h"
#include "growth/bark_levels.h"
#include "growth/tree_builder.h"
#include "tests/growth/test_trees.h"

#include <glm/gtc/packing.hpp>
#include <gtest/gtest.h>
#include <glm/common.hpp>

#include <cfloat>
#include <cstring>

namespace {

struct GrownMesh {
    growth::TreeResult tree;
    std::vector<uint32_t> indices; // the bark's implied triangle list
    engine::TreeMeshDesc desc;     // the bark as the renderer takes it
    std::vector<glm::vec3> positions; // decoded
};

GrownMesh grow()
{
    GrownMesh m;
    growth::TreeBuilder builder;
    builder.build(growth::testing::twoVolumeTree(11), m.tree);
    m.indices = growth::barkIndices(m.tree.bark);
    const growth::BarkMesh& bark = m.tree.bark;
    m.desc.vertices = {reinterpret_cast<const engine::TreeVertex*>(bark.vertices.data()), bark.vertices.size()};
    m.desc.vertexBox = {bark.box.origin, bark.box.extent};
    m.desc.indices = m.indices;
    for (size_t i = 0; i < bark.vertices.size(); ++i)
        m.positions.push_back(bark.position(i));
    return m;
}

// Bounds of the vertices a triangle list uses.
void usedBounds(std::span<const glm::vec3> v, std::span<const uint32_t> indices, glm::vec3& lo, glm::vec3& hi)
{
    lo = glm::vec3(FLT_MAX);
    hi = glm::vec3(-FLT_MAX);
    for (uint32_t i : indices) {
        lo = glm::min(lo, v[i]);
        hi = glm::max(hi, v[i]);
    }
}

TEST(SimplifiedBark, LevelsHaveFewerTrianglesAndKeepTheTreesExtent)
{
    GrownMesh m = grow();
    const std::vector<uint32_t>& full = m.indices;
    ASSERT_GT(full.size(), 3000u);
    engine::SimplifiedBark s = engine::simplifiedBark(m.desc);
    ASSERT_EQ(s.near.size() % 3, 0u);
    ASSERT_EQ(s.reduced.size() % 3, 0u);
    // The mesher's rings along smooth, thin branches are what the near level drops: at most 60% stay.
    EXPECT_LT(s.near.size(), full.size() * 6 / 10);
    EXPECT_GT(s.near.size(), 0u);
    EXPECT_LE(s.reduced.size(), s.near.size());
    for (uint32_t i : s.near)
        ASSERT_LT(i, m.positions.size());
    for (uint32_t i : s.reduced)
        ASSERT_LT(i, m.positions.size());

    // No branch goes missing: the used bounds stay within the error bound of the full mesh's.
    glm::vec3 lo, hi, nearLo, nearHi, reducedLo, reducedHi;
    usedBounds(m.positions, full, lo, hi);
    usedBounds(m.positions, s.near, nearLo, nearHi);
    usedBounds(m.positions, s.reduced, reducedLo, reducedHi);
    const float extent = glm::max(hi.x - lo.x, glm::max(hi.y - lo.y, hi.z - lo.z));
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(nearLo[a], lo[a], engine::kNearBarkError * extent * 2);
        EXPECT_NEAR(nearHi[a], hi[a], engine::kNearBarkError * extent * 2);
        EXPECT_NEAR(reducedLo[a], lo[a], engine::kReducedBarkError * extent * 2);
        EXPECT_NEAR(reducedHi[a], hi[a], engine::kReducedBarkError * extent * 2);
    }
}

TEST(SimplifiedBark, TheQuickLevelsForEditsKeepTheExtentWithoutANearLevel)
{
    GrownMesh m = grow();
    const std::vector<uint32_t>& full = m.indices;
    engine::SimplifiedBark quick = engine::quickSimplifiedBark(m.desc);
    EXPECT_TRUE(quick.near.empty()); // the renderer draws the full mesh instead
    ASSERT_EQ(quick.reduced.size() % 3, 0u);
    EXPECT_GT(quick.reduced.size(), 0u);
    EXPECT_LT(quick.reduced.size(), full.size() / 2);
    glm::vec3 lo, hi, qLo, qHi;
    usedBounds(m.positions, full, lo, hi);
    usedBounds(m.positions, quick.reduced, qLo, qHi);
    const float extent = glm::max(hi.x - lo.x, glm::max(hi.y - lo.y, hi.z - lo.z));
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(qLo[a], lo[a], engine::kReducedBarkError * extent * 2);
        EXPECT_NEAR(qHi[a], hi[a], engine::kReducedBarkError * extent * 2);
    }
}

TEST(SimplifiedBark, ImpliedLevelsAreTakenInsteadOfSimplifying)
{
    // A mesh that implies its own levels (a grown tree's tube grids) gets exactly those, from both
    // entry points, the quick one with its near level.
    GrownMesh m = grow();
    m.desc.writeLevel = [&](float error, std::vector<uint32_t>& out) {
        growth::barkLevelIndices(m.tree.bark, error, out);
    };
    std::vector<uint32_t> near, reduced;
    growth::barkLevelIndices(m.tree.bark, engine::kNearBarkError, near);
    growth::barkLevelIndices(m.tree.bark, engine::kReducedBarkError, reduced);
    ASSERT_FALSE(near.empty());
    for (const engine::SimplifiedBark& s : {engine::simplifiedBark(m.desc), engine::quickSimplifiedBark(m.desc)}) {
        EXPECT_EQ(s.near, near);
        EXPECT_EQ(s.reduced, reduced);
    }
}

TEST(SimplifiedBark, ATreeWithoutBarkHasNoLevels)
{
    engine::SimplifiedBark full = engine::simplifiedBark(engine::TreeMeshDesc{});
    engine::SimplifiedBark quick = engine::quickSimplifiedBark(engine::TreeMeshDesc{});
    EXPECT_TRUE(full.near.empty() && full.reduced.empty());
    EXPECT_TRUE(quick.near.empty() && quick.reduced.empty());
}

TEST(SimplifiedBark, IsDeterministic)
{
    GrownMesh m = grow();
    engine::SimplifiedBark a = engine::simplifiedBark(m.desc);
    engine::SimplifiedBark b = engine::simplifiedBark(m.desc);
    EXPECT_EQ(a.near, b.near);
    EXPECT_EQ(a.reduced, b.reduced);
}

TEST(LeafHelpers, SpreadVisitsEveryLeafOnceAndMeanSizeAverages)
{
    std::vector<engine::LeafCard> leaves(1000);
    for (size_t i = 0; i < leaves.size(); ++i) {
        leaves[i] = {};
        leaves[i].position[0] = uint16_t(i);
        leaves[i].size = glm::packHalf1x16(i % 2 ? 0.1f : 0.3f);
    }
    std::vector<engine::LeafCard> spread(leaves.size());
    engine::spreadLeaves(leaves, spread.data());
    std::vector<int> seen(leaves.size(), 0);
    for (const engine::LeafCard& l : spread)
        seen[l.position[0]]++;
    for (int n : seen)
        EXPECT_EQ(n, 1);
    // A prefix (what a thinned level draws) spans the whole tree, not its first branches.
    uint16_t maxInPrefix = 0;
    for (size_t i = 0; i < 100; ++i)
        maxInPrefix = std::max(maxInPrefix, spread[i].position[0]);
    EXPECT_GT(maxInPrefix, 900);
    EXPECT_NEAR(engine::meanLeafSize(leaves), 0.2f, 5e-4f); // half floats
    EXPECT_EQ(engine::meanLeafSize({}), 0.0f);
}

} // namespace
