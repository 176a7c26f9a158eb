// Seed branches (TreeSpec::seeds): the grower's side of growth volumes on a sketched tree
// (docs/sketch-model.md, "Growth volumes on a sketched tree").
#include "growth/grower.h"
#include "growth/sketch/sketch_tree.h"
#include "growth/two_line.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace growth;

namespace {

// A straight upright trunk 8 m tall (a host of the crown volume, 3-9 m) and a limb ending at 2.5 m,
// below the crown (no volume).
TreeSpec seededTree()
{
    TreeSpec spec;
    spec.seed = 11;
    spec.sketch = std::make_shared<const sketch::SketchTree>();
    spec.volumes.push_back(makeVolume({0, 3, 0}, {0, 9, 0}, 6, 2));
    SeedBranch trunk;
    for (int i = 0; i <= 16; ++i)
        trunk.nodes.push_back({{0, 0.5f * float(i), 0}, {1, 0, 0}, 0.5f * float(i), 0.2f - 0.15f * float(i) / 16.0f});
    trunk.volume = 0;
    SeedBranch limb;
    for (int i = 0; i <= 4; ++i)
        limb.nodes.push_back({{0.5f * float(i), 2.0f + 0.125f * float(i), 0}, {0, 1, 0}, 0.515388f * float(i), 0.05f});
    limb.parent = 0;
    limb.level = 1;
    spec.seeds = {trunk, limb};
    return spec;
}

TEST(SeedBranches, ValidateSpecChecksThem)
{
    TreeSpec spec = seededTree();
    EXPECT_EQ(validateSpec(spec), nullptr);
    TreeSpec noSketch = spec;
    noSketch.sketch.reset();
    EXPECT_NE(validateSpec(noSketch), nullptr);
    TreeSpec noVolumes = spec;
    noVolumes.volumes.clear();
    EXPECT_NE(validateSpec(noVolumes), nullptr);
    TreeSpec badParent = spec;
    badParent.seeds[1].parent = 1;
    EXPECT_NE(validateSpec(badParent), nullptr);
    TreeSpec badVolume = spec;
    badVolume.seeds[1].volume = 1;
    EXPECT_NE(validateSpec(badVolume), nullptr);
    TreeSpec shortHost = spec;
    shortHost.seeds[0].nodes.resize(1);
    EXPECT_NE(validateSpec(shortHost), nullptr);
    TreeSpec sketchOnly;
    sketchOnly.sketch = spec.sketch;
    EXPECT_EQ(validateSpec(sketchOnly), nullptr);
}

TEST(SeedBranches, HostsGrowTheirChildrenInTheirVolumeAndKeepTheirOwnNodes)
{
    const TreeSpec spec = seededTree();
    const Skeleton s = growSkeleton(spec);
    ASSERT_GT(s.branches.size(), 30u);
    for (size_t i = 0; i < 2; ++i) {
        const Branch& b = s.branches[i];
        EXPECT_FALSE(b.growing);
        EXPECT_FALSE(b.trunk);
        ASSERT_EQ(b.nodeCount, spec.seeds[i].nodes.size());
        EXPECT_EQ(0, std::memcmp(s.begin(b), spec.seeds[i].nodes.data(), b.nodeCount * sizeof(Node))) << "seed " << i;
    }
    EXPECT_EQ(s.branches[1].childCount, 0u); // outside every volume: grows nothing
    const Volume& v = spec.volumes[0];
    float tip = -1;
    for (size_t b = 2; b < s.branches.size(); ++b) {
        const Branch& br = s.branches[b];
        EXPECT_FALSE(br.trunk);
        EXPECT_EQ(br.volume, 0);
        ASSERT_GE(br.parent, 0);
        EXPECT_NE(br.parent, 1);
        EXPECT_EQ(br.level, s.branches[size_t(br.parent)].level + 1);
        for (const Node* n = s.begin(br); n != s.end(br); ++n)
            EXPECT_TRUE(contains(v, n->position, 1e-3f)) << "branch " << b;
        if (br.parent == 0) {
            // A bud below the volume's bottom does not sprout; a grown branch is at most half as thick
            // as its host there.
            EXPECT_GE(s.begin(br)->position.y, 3.0f);
            EXPECT_LE(s.begin(br)->radius, 0.5f * s.nodes[br.attachNode].radius * 1.0001f);
        }
        if (br.childCount == 0 && br.nodeCount >= 1) {
            const float r = s.begin(br)[br.nodeCount - 1].radius;
            if (tip < 0)
                tip = r;
            EXPECT_FLOAT_EQ(r, tip); // the pipe model's tips are equal
        }
    }
    EXPECT_GT(tip, 0.0f);
}

TEST(SeedBranches, MaxLevelAndDeterminism)
{
    TreeSpec spec = seededTree();
    spec.volumes[0].params.maxLevel = 1;
    const Skeleton s = growSkeleton(spec);
    ASSERT_GT(s.branches.size(), 2u);
    for (size_t b = 2; b < s.branches.size(); ++b)
        EXPECT_EQ(s.branches[b].level, 1);
    const Skeleton again = growSkeleton(spec);
    ASSERT_EQ(again.nodes.size(), s.nodes.size());
    EXPECT_EQ(0, std::memcmp(again.nodes.data(), s.nodes.data(), s.nodes.size() * sizeof(Node)));
}

} // namespace
