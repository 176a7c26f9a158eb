// Both methods on one tree (docs/sketch-model.md, "Growth volumes on a sketched tree"): the first sketch
// of Fig. 3.1 with a stacked growth volume around its upper limbs, replayed from
// scenes/scripts/sketch/both_methods.json.
#include "sketch_test_util.h"

#include "growth/forest_grower.h"
#include "growth/scene/expand.h"
#include "growth/scene/scene_save.h"
#include "growth/sketch/sketch_hosts.h"
#include "growth/tree_builder.h"
#include "growth/tree_hash.h"

#include <cstring>

namespace {

using namespace sylva::sketch_testing;

constexpr const char* kScript = "scenes/scripts/sketch/both_methods.json";
constexpr float kWallTolerance = 1e-3f; // the grower clamps at 0.97 R and 0.99 h; this is float slack

struct Grown {
    growth::TreeSpec spec;
    growth::TreeResult result;
};

Grown grow(const scene::Scene& doc)
{
    scene::ExpandResult e = scene::expandScene(doc, "doc");
    EXPECT_TRUE(e.errors.empty()) << (e.errors.empty() ? "" : scene::formatError(e.errors[0]));
    Grown g;
    if (e.trees.empty()) {
        ADD_FAILURE() << "no tree";
        return g;
    }
    g.spec = e.trees[0].spec;
    growth::TreeBuilder builder;
    builder.build(g.spec, g.result);
    return g;
}

struct Fixture {
    scene::Scene doc;
    scene::EditHistory history;
};

Fixture both()
{
    Fixture f{canvas(), {}};
    replay(f.doc, kScript, f.history);
    return f;
}

TEST(BothMethods, TheTreeHasASketchAndAVolume)
{
    Fixture f = both();
    ASSERT_EQ(f.doc.trees.size(), 1u);
    EXPECT_TRUE(f.doc.trees[0].sketch);
    EXPECT_EQ(f.doc.trees[0].volumes.size(), 1u);
    Grown g = grow(f.doc);
    EXPECT_TRUE(g.spec.sketch);
    EXPECT_EQ(g.spec.seeds.size(), g.spec.sketch->branches.size());
}

TEST(BothMethods, GrownBranchesSproutFromHostsAndStayInTheirVolume)
{
    Fixture f = both();
    Grown g = grow(f.doc);
    const sketch::SketchTree& sk = *g.spec.sketch;
    const size_t sketched = sk.branches.size();
    const growth::Skeleton& s = g.result.skeleton;
    ASSERT_GT(s.branches.size(), sketched);
    const std::vector<growth::SeedBranch> seeds = sketch::hostSeeds(sk, g.spec.volumes);
    size_t hosts = 0, outside = 0;
    for (const growth::SeedBranch& sb : seeds) {
        hosts += sb.volume >= 0;
        outside += sb.volume < 0;
    }
    EXPECT_EQ(hosts, 5u);   // the trunk and the four upper limbs
    EXPECT_EQ(outside, 1u);
    EXPECT_EQ(seeds[0].volume, 0); // the trunk's top is in the crown
    EXPECT_EQ(seeds[1].volume, -1); // the lowest limb ends below it
    size_t onSketch = 0;
    std::vector<char> hostWithChildren(sketched, 0);
    for (size_t b = sketched; b < s.branches.size(); ++b) {
        const growth::Branch& br = s.branches[b];
        ASSERT_GE(br.parent, 0);
        ASSERT_LT(size_t(br.parent), b);
        if (size_t(br.parent) < sketched) {
            onSketch++;
            // No grown branch starts on a branch outside every volume (or on a prediction).
            EXPECT_GE(seeds[size_t(br.parent)].volume, 0) << "grown branch " << b << " on sketched branch " << br.parent;
            EXPECT_NE(sk.branches[size_t(br.parent)].kind, sketch::BranchKind::Predicted);
            EXPECT_EQ(br.volume, seeds[size_t(br.parent)].volume);
            hostWithChildren[size_t(br.parent)] = 1;
        } else {
            EXPECT_EQ(br.volume, s.branches[size_t(br.parent)].volume);
        }
        ASSERT_GE(br.volume, 0);
        const growth::Volume& v = g.spec.volumes[size_t(br.volume)];
        for (const growth::Node* n = s.begin(br); n != s.end(br); ++n)
            EXPECT_TRUE(growth::contains(v, n->position, kWallTolerance))
                << "branch " << b << " node " << (n - s.begin(br)) << " leaves volume " << br.volume;
    }
    EXPECT_GT(onSketch, 20u);
    EXPECT_GT(s.branches.size() - sketched, 200u);
    size_t hostsUsed = 0;
    for (char c : hostWithChildren)
        hostsUsed += c;
    EXPECT_GE(hostsUsed, 3u);
    // Grown branches have their own bark and leaves after the sketched bark.
    EXPECT_GT(g.result.leaves.size(), 0u);
    EXPECT_TRUE(s.steps > 1);
}

TEST(BothMethods, AddingTheVolumeLeavesTheSketchedBranchesAlone)
{
    Fixture f = both();
    Grown with = grow(f.doc);
    ASSERT_TRUE(f.history.undo(f.doc, {}).ok);
    Grown without = grow(f.doc);
    const size_t sketched = without.result.skeleton.branches.size();
    ASSERT_EQ(sketched, with.spec.sketch->branches.size());
    const growth::Skeleton& a = without.result.skeleton;
    const growth::Skeleton& b = with.result.skeleton;
    for (size_t i = 0; i < sketched; ++i) {
        const growth::Branch& x = a.branches[i];
        const growth::Branch& y = b.branches[i];
        EXPECT_EQ(x.parent, y.parent);
        ASSERT_EQ(x.nodeCount, y.nodeCount);
        EXPECT_EQ(x.firstNode, y.firstNode);
        EXPECT_EQ(0, std::memcmp(a.begin(x), b.begin(y), x.nodeCount * sizeof(growth::Node))) << "branch " << i;
    }
    // The sketched bark is the start of the bark, the predictions (none here) its end.
    const growth::BarkMesh& ma = without.result.bark;
    const growth::BarkMesh& mb = with.result.bark;
    ASSERT_GT(mb.vertices.size(), ma.vertices.size());
    EXPECT_EQ(0, std::memcmp(ma.vertices.data(), mb.vertices.data(), ma.vertices.size() * sizeof(growth::BarkVertex)));
    EXPECT_EQ(0, std::memcmp(ma.indices.data(), mb.indices.data(), ma.indices.size() * sizeof(uint32_t)));
    EXPECT_EQ(with.result.predictedVertices, 0u);
}

TEST(BothMethods, UndoingTheVolumeGivesTheSketchedTreeBack)
{
    Fixture f = both();
    uint64_t withVolume = growth::hashTree(grow(f.doc).result);
    ASSERT_TRUE(f.history.undo(f.doc, {}).ok);
    uint64_t undone = growth::hashTree(grow(f.doc).result);
    scene::Scene sketchOnly = replayed("scenes/scripts/sketch/fig3_1.json");
    EXPECT_EQ(undone, growth::hashTree(grow(sketchOnly).result));
    EXPECT_NE(undone, withVolume);
    ASSERT_TRUE(f.history.redo(f.doc, {}).ok);
    EXPECT_EQ(growth::hashTree(grow(f.doc).result), withVolume);
}

TEST(BothMethods, SavesAndLoadsBackEqual)
{
    Fixture f = both();
    std::string text = scene::serializeScene(f.doc);
    EXPECT_NE(text.find("\"version\": 2"), std::string::npos);
    scene::LoadResult back = scene::parseScene(text, "saved.json");
    ASSERT_TRUE(back.scene) << (back.errors.empty() ? "" : scene::formatError(back.errors[0]));
    EXPECT_EQ(*back.scene, f.doc);
    EXPECT_EQ(scene::serializeScene(*back.scene), text);
    EXPECT_EQ(growth::hashTree(grow(*back.scene).result), growth::hashTree(grow(f.doc).result));
}

TEST(BothMethods, GrowsTheSameWithOneAndTwoThreads)
{
    Fixture f = both();
    scene::ExpandResult e = scene::expandScene(f.doc, "doc");
    ASSERT_TRUE(e.errors.empty());
    // The tree three times, so two threads really share the work.
    std::vector<growth::TreeSpec> specs(3, e.trees[0].spec);
    std::vector<growth::TreeResult> one, two;
    growth::ForestGrower grower;
    growth::ForestOptions options;
    options.threads = 1;
    grower.grow(specs, one, options);
    options.threads = 2;
    grower.grow(specs, two, options);
    const uint64_t h = growth::hashTree(grow(f.doc).result);
    for (size_t i = 0; i < specs.size(); ++i) {
        EXPECT_EQ(growth::hashTree(one[i]), h);
        EXPECT_EQ(growth::hashTree(two[i]), h);
    }
}

TEST(BothMethods, VolumeEditsWorkOnTheSketchedTree)
{
    Fixture f = both();
    const uint64_t before = growth::hashTree(grow(f.doc).result);
    const scene::ApplyOptions where{.file = "test", .pointer = ""};
    scene::ApplyResult moved = f.history.apply(f.doc, scene::MoveVolume{1, 0, {0.3, 0, 0}}, where);
    ASSERT_TRUE(moved.ok) << scene::formatError(moved.error);
    EXPECT_NE(growth::hashTree(grow(f.doc).result), before);
    ASSERT_TRUE(f.history.undo(f.doc, where).ok);
    EXPECT_EQ(growth::hashTree(grow(f.doc).result), before);
    scene::ApplyResult gone = f.history.apply(f.doc, scene::DeleteVolume{1, 0}, where);
    EXPECT_FALSE(gone.ok); // volume 0 is the root
}

TEST(BothMethods, ASketchedTreeMayNotHaveASpecies)
{
    scene::LoadResult r = scene::parseScene(
        R"({"format": "sylva-scene", "version": 2, "species": [], "trees": [{"id": 1, "position": [0, 0], "species": "x", "sketch": {}}]})",
        "x.json");
    EXPECT_FALSE(r.scene);
}

} // namespace
