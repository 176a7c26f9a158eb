// The work estimate (work_estimate.h): every shipped scene is within budget, hostile scenes are refused
// at the part that makes them too big with the limit in the message, and the estimate is an upper
// bound on what growing really gives.
#include "test_paths.h"

#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"
#include "growth/scene/work_estimate.h"
#include "growth/tree_builder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

scene::Scene parse(const std::string& text)
{
    scene::LoadResult r = scene::parseScene(text, "big.json");
    std::string errors;
    for (const scene::LoadError& e : r.errors)
        errors += scene::formatError(e) + "\n";
    EXPECT_TRUE(r.scene) << errors;
    return r.scene ? *r.scene : scene::Scene{};
}

std::vector<std::string> messages(const std::vector<scene::LoadError>& errors)
{
    std::vector<std::string> out;
    for (const scene::LoadError& e : errors)
        out.push_back(scene::formatError(e));
    return out;
}

// Every scene the project ships or its tests and benchmarks read.
std::vector<fs::path> shippedScenes()
{
    std::vector<fs::path> out;
    for (const char* folder : {"scenes", "scenes/paper", "tests/scenes", "scenes/scripts", "scenes/scripts/sketch"})
        for (const fs::directory_entry& e : fs::directory_iterator(scene_test::sourceDir() / folder))
            if (e.path().extension() == ".json")
                out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

TEST(WorkEstimate, EveryShippedSceneIsWithinTheBudgetToHoldIt)
{
    size_t scenes = 0;
    for (const fs::path& p : shippedScenes()) {
        scene::LoadResult r = scene::loadScene(p);
        if (!r.scene) // edit scripts and species presets are not scenes
            continue;
        ++scenes;
        const scene::WorkEstimate e = scene::estimateWork(*r.scene);
        EXPECT_EQ(messages(scene::checkWork(e, scene::WorkUse::Hold, p.string())), std::vector<std::string>{})
            << p << ": " << scene::describeWork(e);
    }
    EXPECT_GE(scenes, 15u);
}

TEST(WorkEstimate, TheHundredThousandTreeForestCountsItsTreesAndTemplates)
{
    scene::LoadResult r = scene::loadScene(scene_test::sourceDir() / "scenes/forest_100k.json");
    ASSERT_TRUE(r.scene);
    const scene::WorkEstimate e = scene::estimateWork(*r.scene);
    EXPECT_EQ(e.trees, 100000u);
    EXPECT_EQ(e.grown, 32u); // four species of eight variants, each grown once
}

std::string scatters(int scatterCount, int count)
{
    std::string s = R"({"format": "sylva-scene", "version": 1, "terrain": {"size": [100000, 100000]},
      "species": [{"name": "a", "volumes": [{"height": 5, "bottomWidth": 3, "topWidth": 1}]}], "scatter": [)";
    for (int i = 0; i < scatterCount; ++i) {
        s += i ? "," : "";
        s += R"({"count": )";
        s += std::to_string(count);
        s += R"(, "firstId": )";
        s += std::to_string(i * count);
        s += R"(, "minDistance": 1, "species": {"a": 1}})";
    }
    s += "]}";
    return s;
}

TEST(WorkEstimate, ManyScattersOfAMillionTreesAreRefusedAtTheFirstScattersCount)
{
    const scene::Scene s = parse(scatters(20, 1000000));
    const scene::WorkEstimate e = scene::estimateWork(s);
    EXPECT_EQ(e.trees, 20000000u);
    for (scene::WorkUse use : {scene::WorkUse::Expand, scene::WorkUse::Stream, scene::WorkUse::Hold})
        EXPECT_EQ(messages(scene::checkWork(e, use, "big.json")),
                  std::vector<std::string>{"big.json: /scatter/0/count: this scatter implies 1000000 trees; a scene "
                                           "may hold at most 2000000 trees (the whole scene implies 20000000)"});
}

TEST(WorkEstimate, TwoScattersOfAMillionTreesAreWithinTheTreeLimit)
{
    const scene::WorkEstimate e = scene::estimateWork(parse(scatters(2, 1000000)));
    EXPECT_EQ(e.trees, 2000000u);
    EXPECT_TRUE(scene::checkWork(e, scene::WorkUse::Expand, "big.json").empty());
}

TEST(WorkEstimate, AMillionTreesOfSixteenVolumesAreTooMuchToExpand)
{
    std::string templates;
    for (int i = 0; i < 16; ++i)
        templates.append(i ? "," : "").append(R"({"height": 2, "bottomWidth": 3, "topWidth": 2})");
    const scene::Scene s = parse(R"({"format": "sylva-scene", "version": 1, "terrain": {"size": [100000, 100000]},
      "species": [{"name": "tall", "stackCount": 16, "volumes": [)" + templates + R"(]}],
      "scatter": [{"count": 1000000, "firstId": 0, "minDistance": 1, "species": {"tall": 1}}]})");
    const scene::WorkEstimate e = scene::estimateWork(s);
    EXPECT_EQ(messages(scene::checkWork(e, scene::WorkUse::Expand, "big.json")),
              std::vector<std::string>{"big.json: /scatter/0: this scatter takes up to 3.9 GiB to expand; a scene may "
                                       "take at most 2.0 GiB (the whole scene takes up to 3.9 GiB)"});
}

TEST(WorkEstimate, ExcludedIdsAreNotCounted)
{
    scene::Scene s = parse(scatters(1, 100));
    s.scatter[0].exclude = {3, 5, 7};
    EXPECT_EQ(scene::estimateWork(s).trees, 97u);
}

// One explicit tree with the largest bud counts, at a branch budget of `budget`.
std::string bushyTree(int budget)
{
    return R"({"format": "sylva-scene", "version": 1, "branchBudget": )" + std::to_string(budget) + R"(,
      "trees": [{"id": 0, "position": [0, 0], "volumes": [{"cb": [0, 0, 0], "ct": [0, 10, 0],
        "wb": 8, "wt": 4, "firstBuds": 4095, "secondBuds": 1000, "maxLevel": 4}]}]})";
}

TEST(WorkEstimate, ATreeWithTheLargestBranchBudgetIsRefusedAtTheTree)
{
    const scene::WorkEstimate e = scene::estimateWork(parse(bushyTree(1000000)));
    EXPECT_EQ(e.perTree.branches, 1000000u);
    const std::vector<std::string> m = messages(scene::checkWork(e, scene::WorkUse::GrowOne, "big.json"));
    ASSERT_EQ(m.size(), 1u);
    EXPECT_TRUE(m[0].starts_with("big.json: /trees/0: this tree may grow up to 1000000 branches and take ")) << m[0];
    EXPECT_TRUE(m[0].ends_with(" while it grows; one tree may take at most 2.0 GiB (lower branchBudget or the bud "
                               "counts)"))
        << m[0];
    // Expanding it costs nothing much: validate's first step does not refuse it.
    EXPECT_TRUE(scene::checkWork(e, scene::WorkUse::Expand, "big.json").empty());
}

TEST(WorkEstimate, TheSameTreeAtTheDefaultBudgetIsWithinBudget)
{
    const scene::WorkEstimate e = scene::estimateWork(parse(bushyTree(20000)));
    EXPECT_EQ(e.perTree.branches, 20000u);
    EXPECT_TRUE(scene::checkWork(e, scene::WorkUse::Hold, "big.json").empty());
}

TEST(WorkEstimate, ManyUniqueTreesAreTooMuchToHoldButNotToStream)
{
    const scene::WorkEstimate e = scene::estimateWork(parse(scatters(1, 200000)));
    EXPECT_EQ(e.grown, 200000u);
    EXPECT_TRUE(scene::checkWork(e, scene::WorkUse::Stream, "big.json").empty());
    const std::vector<std::string> m = messages(scene::checkWork(e, scene::WorkUse::Hold, "big.json"));
    ASSERT_EQ(m.size(), 1u);
    EXPECT_TRUE(m[0].starts_with("big.json: /scatter/0: this scatter may hold up to ")) << m[0];
    EXPECT_NE(m[0].find("a scene may hold at most 64.0 GiB to render, view or export"), std::string::npos) << m[0];
}

template <class T>
uint64_t capacityBytes(const std::vector<T>& v)
{
    return v.capacity() * sizeof(T);
}

// Grows every tree of a scene and checks each against the estimate: the largest tree's bound, the
// bound of its own part for explicit trees, and the sums.
void expectUpperBound(const scene::Scene& sc, const std::string& path)
{
    const scene::WorkEstimate e = scene::estimateWork(sc);
    scene::ExpandResult x = scene::expandScene(sc);
    ASSERT_TRUE(x.errors.empty()) << path;
    ASSERT_LE(x.trees.size(), e.trees) << path;
    std::map<uint32_t, size_t> explicitIndex;
    for (size_t i = 0; i < sc.trees.size(); ++i)
        explicitIndex[sc.trees[i].id] = i;
    std::map<uint64_t, bool> grownTemplates;
    growth::TreeBuilder builder;
    scene::TreeWork total, held;
    for (const scene::ExpandedTree& t : x.trees) {
        growth::TreeResult result;
        builder.build(t.spec, result);
        const growth::TreeStats s = growth::statsOf(result);
        const scene::TreeWork actual{result.skeleton.branches.size(),
                                     s.leaves,
                                     s.vertices,
                                     s.triangles,
                                     capacityBytes(result.skeleton.branches) + capacityBytes(result.skeleton.nodes) +
                                         capacityBytes(result.bark.vertices) + capacityBytes(result.bark.tubes) +
                                         capacityBytes(result.leaves),
                                     0};
        std::vector<const scene::TreeWork*> bounds = {&e.perTree};
        if (auto it = explicitIndex.find(t.id); it != explicitIndex.end())
            bounds.push_back(&e.parts[it->second].each);
        const std::string what = path + " tree " + std::to_string(t.id);
        for (const scene::TreeWork* b : bounds) {
            EXPECT_LE(actual.branches, b->branches) << what;
            EXPECT_LE(actual.leaves, b->leaves) << what;
            EXPECT_LE(actual.vertices, b->vertices) << what;
            EXPECT_LE(actual.triangles, b->triangles) << what;
            EXPECT_LE(actual.bytes, b->bytes) << what;
            EXPECT_LE(actual.bytes, b->peakBytes) << what;
        }
        total.branches += actual.branches;
        total.triangles += actual.triangles;
        if (!grownTemplates[t.templateKey]) {
            grownTemplates[t.templateKey] = true;
            held.bytes += actual.bytes;
        }
    }
    EXPECT_LE(grownTemplates.size(), e.grown) << path;
    EXPECT_LE(total.branches, e.allTrees.branches) << path;
    EXPECT_LE(total.triangles, e.allTrees.triangles) << path;
    EXPECT_LE(held.bytes, e.held.bytes) << path;
}

void expectUpperBound(const fs::path& path)
{
    scene::LoadResult r = scene::loadScene(path);
    ASSERT_TRUE(r.scene) << path;
    expectUpperBound(*r.scene, path.string());
}

TEST(WorkEstimate, IsAnUpperBoundOnThePapersTrees)
{
    for (const char* name : {"fig3_two_line.json", "fig4_independent.json", "fig7_tropisms.json"})
        expectUpperBound(scene_test::sourceDir() / "scenes/paper" / name);
}

TEST(WorkEstimate, IsAnUpperBoundOnScatteredAndSketchedTrees)
{
    for (const char* name : {"render_forest.json", "sketch_both.json", "sketch_predicted.json", "sketch_leaf_shape.json",
                             "terrain_edited.json"})
        expectUpperBound(scene_test::sourceDir() / "tests/scenes" / name);
}

TEST(WorkEstimate, IsAnUpperBoundOnTheBushiestTreeWhenTheBudgetStopsIt)
{
    expectUpperBound(parse(bushyTree(5000)), "bushy tree");
}

TEST(WorkEstimate, IsAnUpperBoundOnAgedVariantTrees)
{
    expectUpperBound(parse(R"({"format": "sylva-scene", "version": 1, "terrain": {"size": [60, 60]},
      "species": [{"name": "v", "variants": 3, "stackCount": [1, 2], "age": [0.3, 1],
                   "volumes": [{"height": [4, 6], "bottomWidth": 4, "topWidth": 2, "firstBuds": [10, 30]},
                               {"height": 3, "bottomWidth": 3, "topWidth": 1, "secondBuds": [2, 12], "maxLevel": 4}]},
                  {"name": "u", "volumes": [{"height": 5, "bottomWidth": 3, "topWidth": 1}]}],
      "trees": [{"id": 900, "position": [1, 1], "species": "v", "age": 0.5}],
      "scatter": [{"count": 40, "firstId": 0, "minDistance": 3, "species": {"u": 1, "v": 2}}]})"),
                     "variants");
}

} // namespace
