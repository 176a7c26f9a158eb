// Expansion: deterministic, scatter honours minDistance and its area, variants share templates.
#include "test_paths.h"

#include "growth/rng.h"
#include "growth/scene/expand.h"
#include "growth/scene/scatter.h"
#include "growth/scene/scene_load.h"
#include "growth/scene/terrain.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <map>
#include <set>

namespace {

scene::Scene load(const std::string& text)
{
    scene::LoadResult r = scene::parseScene(text, "mem.json");
    std::string errors;
    for (const scene::LoadError& e : r.errors)
        errors += scene::formatError(e) + "\n";
    EXPECT_TRUE(r.scene) << errors;
    return r.scene ? *r.scene : scene::Scene{};
}

scene::Scene forest()
{
    scene::LoadResult r = scene::loadScene(scene_test::sourceDir() / "scenes/forest.json");
    EXPECT_TRUE(r.scene);
    return r.scene ? *r.scene : scene::Scene{};
}

const char* kScatterScene = R"({"format": "sylva-scene", "version": 1, "seed": 11,
  "terrain": {"size": [120, 80], "height": 5, "featureSize": 30},
  "species": [{"name": "a", "volumes": [{"height": [4, 6], "bottomWidth": [3, 4], "topWidth": [1, 2], "tilt": [0, 10]}]},
              {"name": "b", "variants": 3, "stackCount": [1, 2],
               "volumes": [{"height": 5, "bottomWidth": 4, "topWidth": 3},
                           {"height": [2, 3], "bottomWidth": 3, "topWidth": 1, "gravitropism": [-0.5, 0.5]}]}],
  "trees": [{"id": 5, "position": [0, 0], "species": "b"}],
  "scatter": [{"count": 150, "firstId": 1000, "area": {"center": [10, -5], "size": [60, 40]}, "minDistance": 2.5,
               "species": {"a": 1, "b": 2}}]})";

TEST(Expand, IsDeterministic)
{
    scene::Scene s = forest();
    scene::ExpandResult a = scene::expandScene(s);
    scene::ExpandResult b = scene::expandScene(s);
    ASSERT_TRUE(a.errors.empty());
    ASSERT_EQ(a.trees.size(), 322u);
    ASSERT_EQ(a.trees.size(), b.trees.size());
    for (size_t i = 0; i < a.trees.size(); ++i) {
        const scene::ExpandedTree& x = a.trees[i];
        const scene::ExpandedTree& y = b.trees[i];
        EXPECT_EQ(x.id, y.id);
        EXPECT_EQ(x.species, y.species);
        EXPECT_EQ(x.position, y.position);
        EXPECT_EQ(x.rotation, y.rotation);
        EXPECT_EQ(x.scale, y.scale);
        EXPECT_EQ(x.variant, y.variant);
        EXPECT_EQ(x.templateKey, y.templateKey);
        EXPECT_TRUE(growth::sameSpec(x.spec, y.spec)) << "tree " << x.id;
    }
}

TEST(Expand, TreesAreSortedByIdAndValid)
{
    scene::ExpandResult r = scene::expandScene(load(kScatterScene));
    ASSERT_TRUE(r.errors.empty());
    ASSERT_EQ(r.trees.size(), 151u);
    for (size_t i = 1; i < r.trees.size(); ++i)
        EXPECT_LT(r.trees[i - 1].id, r.trees[i].id);
    EXPECT_EQ(r.trees[0].id, 5u);
    EXPECT_EQ(r.trees[1].id, 1000u);
    EXPECT_EQ(r.trees.back().id, 1149u);
    for (const scene::ExpandedTree& t : r.trees) {
        EXPECT_EQ(growth::validateSpec(t.spec), nullptr) << t.id;
        EXPECT_EQ(t.spec.branchBudget, 20000);
    }
}

TEST(Expand, ScatteredTreesRespectMinDistanceAndArea)
{
    scene::Scene s = load(kScatterScene);
    scene::ExpandResult r = scene::expandScene(s);
    ASSERT_TRUE(r.errors.empty());
    std::vector<const scene::ExpandedTree*> scattered;
    for (const scene::ExpandedTree& t : r.trees)
        if (t.id >= 1000)
            scattered.push_back(&t);
    ASSERT_EQ(scattered.size(), 150u);
    for (const scene::ExpandedTree* t : scattered) {
        EXPECT_GE(t->position.x, 10 - 30.0);
        EXPECT_LT(t->position.x, 10 + 30.0);
        EXPECT_GE(t->position.z, -5 - 20.0);
        EXPECT_LT(t->position.z, -5 + 20.0);
        EXPECT_EQ(float(t->position.y), scene::terrainHeight(s, float(t->position.x), float(t->position.z)));
    }
    for (size_t i = 0; i < scattered.size(); ++i)
        for (size_t j = i + 1; j < scattered.size(); ++j) {
            double dx = scattered[i]->position.x - scattered[j]->position.x;
            double dz = scattered[i]->position.z - scattered[j]->position.z;
            EXPECT_GE(std::sqrt(dx * dx + dz * dz), 2.5) << scattered[i]->id << " and " << scattered[j]->id;
        }
    std::map<std::string, int> perSpecies;
    for (const scene::ExpandedTree* t : scattered)
        ++perSpecies[t->species];
    EXPECT_GT(perSpecies["a"], 20); // weights 1 : 2
    EXPECT_GT(perSpecies["b"], perSpecies["a"]);
}

TEST(Expand, VariantsShareTemplates)
{
    scene::ExpandResult r = scene::expandScene(load(kScatterScene));
    ASSERT_TRUE(r.errors.empty());
    std::map<int, const scene::ExpandedTree*> firstOfVariant;
    std::set<uint64_t> uniqueKeys;
    int uniqueTrees = 0;
    for (const scene::ExpandedTree& t : r.trees) {
        if (t.species == "b") {
            ASSERT_GE(t.variant, 0);
            ASSERT_LT(t.variant, 3);
            EXPECT_GE(t.scale, 0.85f);
            EXPECT_LE(t.scale, 1.15f);
            auto [it, first] = firstOfVariant.emplace(t.variant, &t);
            if (!first) {
                EXPECT_EQ(t.templateKey, it->second->templateKey);
                EXPECT_TRUE(growth::sameSpec(t.spec, it->second->spec)) << t.id;
            }
        } else {
            EXPECT_EQ(t.variant, -1);
            EXPECT_EQ(t.scale, 1.0f);
            EXPECT_EQ(t.rotation, 0.0f);
            uniqueKeys.insert(t.templateKey);
            ++uniqueTrees;
        }
    }
    EXPECT_EQ(firstOfVariant.size(), 3u);
    EXPECT_NE(firstOfVariant[0]->templateKey, firstOfVariant[1]->templateKey);
    EXPECT_EQ(int(uniqueKeys.size()), uniqueTrees); // unique trees never share
}

TEST(Expand, UniqueSpeciesTreesDifferAndFollowTheirRanges)
{
    scene::ExpandResult r = scene::expandScene(load(kScatterScene));
    std::set<float> heights;
    for (const scene::ExpandedTree& t : r.trees)
        if (t.species == "a") {
            ASSERT_EQ(t.spec.volumes.size(), 1u);
            const growth::Volume& v = t.spec.volumes[0];
            EXPECT_EQ(v.cb, glm::vec3(0));
            EXPECT_GE(v.height, 4.0f - 1e-4f);
            EXPECT_LE(v.height, 6.0f + 1e-4f);
            EXPECT_GE(v.wb, 3.0f);
            EXPECT_LE(v.wb, 4.0f);
            EXPECT_LE(std::acos(v.axis.y), 10.0f * 3.14159265f / 180.0f + 1e-4f);
            heights.insert(v.height);
        }
    EXPECT_GT(heights.size(), 10u);
}

TEST(Expand, StackedSpeciesLevelsSitOnEachOther)
{
    scene::Scene s = load(kScatterScene);
    const scene::Species& b = *scene::findSpecies(s, "b");
    int twoLevels = 0;
    for (uint64_t seed = 0; seed < 40; ++seed) {
        std::vector<growth::Volume> vs = scene::speciesVolumes(b, seed);
        ASSERT_GE(vs.size(), 1u);
        ASSERT_LE(vs.size(), 2u);
        if (vs.size() == 2) {
            ++twoLevels;
            EXPECT_EQ(vs[1].parent, 0);
            EXPECT_NEAR(glm::length(vs[1].cb - vs[0].ct), 0.0f, 1e-5f);
        }
    }
    EXPECT_GT(twoLevels, 5);
    EXPECT_LT(twoLevels, 35);
}

TEST(Expand, TreeSeedsAndExplicitRotation)
{
    scene::Scene s = load(R"({"format": "sylva-scene", "version": 1, "seed": 3,
      "trees": [{"id": 1, "position": [0, 0], "rotation": 90, "volumes": [{"cb": [0, 0, 0], "ct": [0, 4, 0], "wb": 2, "wt": 1}]},
                {"id": 2, "position": [5, 0], "seed": 77, "volumes": [{"cb": [0, 0, 0], "ct": [0, 4, 0], "wb": 2, "wt": 1}]}]})");
    scene::ExpandResult r = scene::expandScene(s);
    ASSERT_EQ(r.trees.size(), 2u);
    EXPECT_EQ(r.trees[0].spec.seed, growth::hash64(3, 1));
    // Explicit trees never share a grown template, even with equal seeds.
    EXPECT_NE(r.trees[0].templateKey, r.trees[0].spec.seed);
    EXPECT_NE(r.trees[0].templateKey, r.trees[1].templateKey);
    EXPECT_NEAR(r.trees[0].rotation, 1.5707963f, 1e-6f);
    EXPECT_EQ(r.trees[1].spec.seed, 77u);
    EXPECT_EQ(r.trees[1].variant, -1);
}

TEST(Expand, AScatterThatCannotBePlacedNamesItsPointer)
{
    scene::LoadResult loaded = scene::loadScene(scene_test::badFixture("scatter_cannot_place.json"));
    ASSERT_TRUE(loaded.scene); // fits the packing bound, so it loads ...
    scene::ExpandResult r = scene::expandScene(*loaded.scene, "x.json");
    ASSERT_EQ(r.errors.size(), 1u); // ... but dart throwing cannot place 600 trees 2 m apart in 50 x 50 m
    EXPECT_EQ(r.errors[0].pointer, "/scatter/0");
    EXPECT_NE(r.errors[0].reason.find("placed only"), std::string::npos);
    EXPECT_TRUE(r.trees.empty());
}

TEST(Scatter, PoissonDiskIsDeterministicAndSeeded)
{
    scene::PoissonOptions o{.center = {0, 0}, .size = {50, 50}, .minDistance = 3, .count = 100, .seed = 9};
    auto a = scene::poissonDisk(o);
    auto b = scene::poissonDisk(o);
    EXPECT_EQ(a, b);
    ASSERT_EQ(a.size(), 100u);
    o.seed = 10;
    EXPECT_NE(scene::poissonDisk(o), a);
}

TEST(Scatter, HugeSparseAreasUseLittleMemory)
{
    scene::PoissonOptions o{.center = {0, 0}, .size = {100000, 100000}, .minDistance = 0.01, .count = 1000, .seed = 1};
    EXPECT_EQ(scene::poissonDisk(o).size(), 1000u);
}

TEST(Terrain, DeterministicBoundedAndSeeded)
{
    scene::Terrain t;
    t.height = 8;
    t.featureSize = 25;
    float lo = 1e9f, hi = -1e9f;
    for (int i = -50; i <= 50; ++i)
        for (int j = -50; j <= 50; ++j) {
            float h = scene::terrainHeight(t, 5, float(i), float(j));
            EXPECT_EQ(h, scene::terrainHeight(t, 5, float(i), float(j)));
            EXPECT_LE(std::abs(h), 8.0f);
            lo = std::min(lo, h);
            hi = std::max(hi, h);
        }
    EXPECT_GT(hi - lo, 2.0f); // hills, not a plane
    EXPECT_NE(scene::terrainHeight(t, 5, 3.3f, 4.4f), scene::terrainHeight(t, 6, 3.3f, 4.4f));
    // Continuous: no steps between close points.
    EXPECT_NEAR(scene::terrainHeight(t, 5, 10.0f, 10.0f), scene::terrainHeight(t, 5, 10.01f, 10.0f), 0.05f);
    t.height = 0;
    EXPECT_EQ(scene::terrainHeight(t, 5, 3.3f, 4.4f), 0.0f);
}

} // namespace
