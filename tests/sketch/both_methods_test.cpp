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

// n vertices of a from ai on are b's from bi on: the same normals, uv and flags, and the same positions
// but for one quantization step of b's box (a merged mesh quantizes its parts' positions again).
void expectSameVertices(const growth::BarkMesh& a, size_t ai, const growth::BarkMesh& b, size_t bi, size_t n)
{
    const float step = glm::length(b.box.extent) / 65535.0f;
    for (size_t k = 0; k < n; ++k) {
        const growth::BarkVertex &x = a.vertices[ai + k], &y = b.vertices[bi + k];
        ASSERT_EQ(0, std::memcmp(x.normal, y.normal, sizeof(x.normal))) << "vertex " << k;
        ASSERT_EQ(0, std::memcmp(x.uv, y.uv, sizeof(x.uv))) << "vertex " << k;
        ASSERT_EQ(x.position[3], y.position[3]) << "vertex " << k;
        ASSERT_LE(glm::length(a.position(ai + k) - b.position(bi + k)), step) << "vertex " << k;
    }
}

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

const scene::ApplyOptions kWhere{.file = "test", .pointer = ""};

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
    expectSameVertices(ma, 0, mb, 0, ma.vertices.size());
    EXPECT_EQ(0, std::memcmp(ma.tubes.data(), mb.tubes.data(), ma.tubes.size() * sizeof(growth::BarkTube)));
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
    const scene::ApplyOptions& where = kWhere;
    scene::ApplyResult moved = f.history.apply(f.doc, scene::MoveVolume{1, 0, {0.3, 0, 0}}, where);
    ASSERT_TRUE(moved.ok) << scene::formatError(moved.error);
    EXPECT_NE(growth::hashTree(grow(f.doc).result), before);
    ASSERT_TRUE(f.history.undo(f.doc, where).ok);
    EXPECT_EQ(growth::hashTree(grow(f.doc).result), before);
    scene::ApplyResult gone = f.history.apply(f.doc, scene::DeleteVolume{1, 0}, where);
    EXPECT_FALSE(gone.ok); // volume 0 is the root
}

scene::Volume crown()
{
    scene::Volume v;
    v.name = "crown";
    v.shape = scene::Frustum{{0, 2.6, 0}, {0, 6.6, 0}, 5.0, 1.2};
    return v;
}

void apply(Fixture& f, const scene::Command& c)
{
    scene::ApplyResult r = f.history.apply(f.doc, c, kWhere);
    ASSERT_TRUE(r.ok) << scene::formatError(r.error);
}

// Every grown branch's nodes are in its volume; returns how many grown branches sit on sketch branch `host`.
size_t grownOn(const Grown& g, size_t host)
{
    const growth::Skeleton& s = g.result.skeleton;
    const size_t sketched = g.spec.sketch->branches.size();
    size_t n = 0;
    for (size_t b = sketched; b < s.branches.size(); ++b) {
        const growth::Branch& br = s.branches[b];
        n += size_t(br.parent) == host;
        const growth::Volume& v = g.spec.volumes[size_t(br.volume)];
        for (const growth::Node* p = s.begin(br); p != s.end(br); ++p)
            EXPECT_TRUE(growth::contains(v, p->position, kWallTolerance)) << "branch " << b;
    }
    return n;
}

TEST(BothMethods, EveryVolumeCommandEditsTheSketchedTreesVolumes)
{
    Fixture f = both();
    const uint64_t one = growth::hashTree(grow(f.doc).result);
    EXPECT_EQ(grownOn(grow(f.doc), 1), 0u);

    // An independent volume around the lowest limb's tip: that limb becomes its host. It is not
    // snapped onto a trunk (there is no grown one) and grows no sub-trunk.
    scene::Volume side;
    side.kind = scene::VolumeKind::Independent;
    side.parent = 0;
    side.attach = scene::Vec3{0, 1.3, 0};
    side.shape = scene::Frustum{{-1.7, 1.6, -1.7}, {-1.7, 3.4, -1.7}, 1.8, 1.0};
    apply(f, scene::AddVolume{1, side});
    Grown two = grow(f.doc);
    ASSERT_EQ(two.spec.volumes.size(), 2u);
    EXPECT_EQ(sketch::hostSeeds(*two.spec.sketch, two.spec.volumes)[1].volume, 1);
    EXPECT_GT(grownOn(two, 1), 0u);
    for (size_t b = two.spec.sketch->branches.size(); b < two.result.skeleton.branches.size(); ++b)
        EXPECT_FALSE(two.result.skeleton.branches[b].trunk);

    // setVolumeParams: maxLevel 2 on the crown: its grown branches stop at level 2.
    scene::SetVolumeParams params{1, 0, {}, uint32_t(scene::ParamField::MaxLevel)};
    params.params.maxLevel = 2;
    apply(f, params);
    Grown capped = grow(f.doc);
    size_t crownBranches = 0;
    for (size_t b = capped.spec.sketch->branches.size(); b < capped.result.skeleton.branches.size(); ++b) {
        const growth::Branch& br = capped.result.skeleton.branches[b];
        if (br.volume == 0) {
            crownBranches++;
            EXPECT_LE(br.level, 2);
        }
    }
    EXPECT_GT(crownBranches, 20u);

    // setVolume and moveVolume: a narrower crown holds fewer limb tips; the grown branches follow.
    apply(f, scene::SetVolume{1, 0, scene::Frustum{{0, 3.5, 0}, {0, 6.6, 0}, 3.0, 1.0}});
    Grown narrow = grow(f.doc);
    std::vector<growth::SeedBranch> seeds = sketch::hostSeeds(*narrow.spec.sketch, narrow.spec.volumes);
    EXPECT_EQ(seeds[2].volume, -1); // its tip is at 3.3 m, under the new bottom
    EXPECT_EQ(grownOn(narrow, 2), 0u);
    EXPECT_GT(grownOn(narrow, 0), 0u);
    apply(f, scene::MoveVolume{1, 0, {0, 0.2, 0}});
    grownOn(grow(f.doc), 0);

    // deleteVolume of the side volume, then undo everything back to the script's tree.
    apply(f, scene::DeleteVolume{1, 1});
    EXPECT_EQ(grow(f.doc).spec.volumes.size(), 1u);
    for (int i = 0; i < 5; ++i)
        ASSERT_TRUE(f.history.undo(f.doc, kWhere).ok);
    EXPECT_EQ(growth::hashTree(grow(f.doc).result), one);
}

TEST(BothMethods, PredictionsStayTheTailAndHostNothing)
{
    // Fig. 3.6: nine predictions on the trunk, the last one still shown (predicted branches).
    Fixture f{canvas(), {}};
    replay(f.doc, "scenes/scripts/sketch/fig3_6.json", f.history);
    Grown without = grow(f.doc);
    ASSERT_GT(without.result.predictedVertices, 0u);
    scene::Volume v = crown();
    apply(f, scene::AddVolume{1, v});
    Grown with = grow(f.doc);
    const sketch::SketchTree& sk = *with.spec.sketch;
    size_t predictedInside = 0;
    for (size_t i = 0; i < sk.branches.size(); ++i)
        if (sk.branches[i].kind == sketch::BranchKind::Predicted) {
            EXPECT_EQ(with.spec.seeds[i].volume, -1);
            predictedInside += growth::contains(with.spec.volumes[0], with.spec.seeds[i].nodes.back().position);
        }
    EXPECT_GT(predictedInside, 0u); // so the rule, not the geometry, keeps them from hosting
    const growth::Skeleton& s = with.result.skeleton;
    for (size_t b = sk.branches.size(); b < s.branches.size(); ++b) {
        if (size_t(s.branches[b].parent) < sk.branches.size()) {
            EXPECT_NE(sk.branches[size_t(s.branches[b].parent)].kind, sketch::BranchKind::Predicted);
        }
    }

    // The bark: the sketched ordinary branches, the grown ones, then the same predicted tail.
    const growth::BarkMesh& a = without.result.bark;
    const growth::BarkMesh& b = with.result.bark;
    const uint32_t pv = without.result.predictedVertices, pt = without.result.predictedTubes;
    ASSERT_EQ(with.result.predictedVertices, pv);
    ASSERT_EQ(with.result.predictedTubes, pt);
    const size_t pi = 3 * growth::triangleCount(std::span(a.tubes).last(pt));
    const std::vector<uint32_t> aIndices = growth::barkIndices(a), bIndices = growth::barkIndices(b);
    const size_t grownVertices = b.vertices.size() - a.vertices.size();
    ASSERT_GT(grownVertices, 0u);
    const size_t ordinary = a.vertices.size() - pv, ordinaryIndices = aIndices.size() - pi;
    expectSameVertices(a, 0, b, 0, ordinary);
    expectSameVertices(a, ordinary, b, b.vertices.size() - pv, pv);
    for (size_t i = 0; i < ordinaryIndices; ++i)
        ASSERT_EQ(aIndices[i], bIndices[i]);
    for (size_t i = 0; i < pi; ++i)
        ASSERT_EQ(aIndices[ordinaryIndices + i] + grownVertices, bIndices[bIndices.size() - pi + i]);
    for (size_t i = ordinaryIndices; i < bIndices.size() - pi; ++i) {
        ASSERT_GE(bIndices[i], ordinary);
        ASSERT_LT(bIndices[i], ordinary + grownVertices);
    }
    for (size_t i = ordinary; i < ordinary + grownVertices; ++i)
        ASSERT_NE(b.vertices[i].position[3], growth::kSuggestion);
}

TEST(BothMethods, AGrowthAnimationStopsPartWay)
{
    Fixture f = both();
    scene::ExpandResult e = scene::expandScene(f.doc, "doc");
    ASSERT_TRUE(e.errors.empty());
    growth::TreeBuilder builder;
    growth::TreeResult full, part;
    builder.build(e.trees[0].spec, full);
    growth::BuildOptions options;
    options.maxSteps = 3;
    builder.build(e.trees[0].spec, part, options);
    EXPECT_EQ(part.skeleton.steps, 3);
    EXPECT_LT(part.skeleton.branches.size(), full.skeleton.branches.size());
    EXPECT_GT(part.skeleton.branches.size(), e.trees[0].spec.seeds.size());
    // The same builder again gives the full tree bit for bit.
    growth::TreeResult again;
    builder.build(e.trees[0].spec, again);
    EXPECT_EQ(growth::hashTree(again), growth::hashTree(full));
}

TEST(BothMethods, AHandWrittenFileChecksItsVolumes)
{
    const std::string head = R"({"format": "sylva-scene", "version": 2, "trees": [{"id": 1, "position": [0, 0], "sketch": {"branches": [{"id": 0, "left": [[-0.1, 0, 0], [-0.05, 5, 0]], "right": [[0.1, 0, 0], [0.05, 5, 0]]}]}, "volumes": )";
    scene::LoadResult good = scene::parseScene(head + R"([{"cb": [0, 2, 0], "ct": [0, 6, 0], "wb": 4, "wt": 1}]}]})", "x.json");
    ASSERT_TRUE(good.scene) << (good.errors.empty() ? "" : scene::formatError(good.errors[0]));
    Grown g = grow(*good.scene);
    EXPECT_EQ(g.spec.seeds.size(), 1u);
    EXPECT_EQ(g.spec.seeds[0].volume, 0);
    EXPECT_GT(g.result.skeleton.branches.size(), 1u);
    scene::LoadResult bad = scene::parseScene(head + R"([{"cb": [0, 2, 0], "ct": [0, 6, 0], "wb": 4, "wt": 1}, {"parent": 3, "cb": [0, 2, 0], "ct": [0, 6, 0], "wb": 4, "wt": 1}]}]})", "x.json");
    ASSERT_FALSE(bad.scene);
    ASSERT_FALSE(bad.errors.empty());
    EXPECT_EQ(bad.errors[0].pointer, "/trees/0/volumes/1/parent");
    scene::LoadResult v1 = scene::parseScene(R"({"format": "sylva-scene", "version": 1, "trees": [{"id": 1, "position": [0, 0], "sketch": {}, "volumes": [{"cb": [0, 2, 0], "ct": [0, 6, 0], "wb": 4, "wt": 1}]}]})", "x.json");
    EXPECT_FALSE(v1.scene);
}

TEST(BothMethods, ASketchedTreeMayNotHaveASpecies)
{
    scene::LoadResult r = scene::parseScene(
        R"({"format": "sylva-scene", "version": 2, "species": [], "trees": [{"id": 1, "position": [0, 0], "species": "x", "sketch": {}}]})",
        "x.json");
    EXPECT_FALSE(r.scene);
}

} // namespace
