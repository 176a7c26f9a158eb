// A species' optional "seedName": read strictly, saved back, unique among the scene's seed names, and the
// key of its randomness (its variants' templates and its place in a scatter's draw order), so a species
// renamed with its old name as seed name grows every tree as before.
#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"
#include "growth/scene/scene_save.h"

#include <gtest/gtest.h>

#include <string>

namespace {

// Two variant species in one scatter; `a` and `b` are their names, `aSeed` an optional seedName of the first.
std::string twoSpecies(const std::string& a, const std::string& b, const std::string& aSeed = "")
{
    std::string seed = aSeed.empty() ? "" : R"("seedName": ")" + aSeed + R"(", )";
    return R"({"format": "sylva-scene", "version": 1, "seed": 9,
      "species": [
        {"name": ")" + a + R"(", )" + seed + R"("variants": 4, "stackCount": [1, 2], "volumes": [
          {"height": [3, 5], "bottomWidth": [2, 3], "topWidth": [1, 2], "tilt": [0, 10]},
          {"height": [1, 2], "bottomWidth": [1, 2], "topWidth": [0.5, 1]}]},
        {"name": ")" + b + R"(", "volumes": [{"height": [6, 8], "bottomWidth": 2, "topWidth": 0.5}]}],
      "scatter": [{"count": 60, "firstId": 1, "minDistance": 3, "species": {")" + a + R"(": 1.5, ")" + b + R"(": 1}}]})";
}

scene::Scene load(const std::string& text)
{
    scene::LoadResult r = scene::parseScene(text, "seed.json");
    EXPECT_TRUE(r.scene) << (r.errors.empty() ? "" : scene::formatError(r.errors[0]));
    return r.scene ? *r.scene : scene::Scene{};
}

std::string firstError(const std::string& text)
{
    scene::LoadResult r = scene::parseScene(text, "seed.json");
    return r.errors.empty() ? "no error" : scene::formatError(r.errors[0]);
}

TEST(SeedName, IsReadAndSavedBack)
{
    const scene::Scene s = load(twoSpecies("oak", "pine", "acorn"));
    ASSERT_EQ(s.species.size(), 2u);
    EXPECT_EQ(s.species[0].seedName, "acorn");
    EXPECT_EQ(scene::speciesSeedName(s.species[0]), "acorn");
    EXPECT_FALSE(s.species[1].seedName);
    EXPECT_EQ(scene::speciesSeedName(s.species[1]), "pine");
    const std::string saved = scene::serializeScene(s);
    EXPECT_NE(saved.find(R"("seedName": "acorn")"), std::string::npos);
    EXPECT_EQ(load(saved), s);
    EXPECT_EQ(scene::serializeScene(load(saved)), saved);
}

TEST(SeedName, BadOrSharedSeedNamesAreErrors)
{
    EXPECT_EQ(firstError(twoSpecies("oak", "pine", "big oak")),
              "seed.json: /species/0/seedName: species names are 1-64 characters of A-Z a-z 0-9 _ -, got \"big oak\"");
    EXPECT_EQ(firstError(twoSpecies("oak", "pine", "pine")),
              "seed.json: /species/1/name: species \"pine\" and \"oak\" have the same seed name \"pine\" (a seedName, "
              "or the name without one, must be unique)");
    std::string twice = twoSpecies("oak", "pine", "x");
    twice.replace(twice.find(R"("name": "pine", )"), 16, R"("name": "pine", "seedName": "x", )");
    EXPECT_EQ(firstError(twice).substr(0, 40), "seed.json: /species/1/seedName: species ");
    // A seed name equal to its own name is allowed (and kept).
    EXPECT_EQ(load(twoSpecies("oak", "pine", "oak")).species[0].seedName, "oak");
}

// Renamed by hand: the first species takes a name that sorts after the second, with its old name as seed
// name; every tree stands, picks its species and draws its template as before.
TEST(SeedName, KeysTemplatesAndTheScattersDrawOrder)
{
    const scene::ExpandResult before = scene::expandScene(load(twoSpecies("beech", "pine")));
    const scene::ExpandResult renamed = scene::expandScene(load(twoSpecies("zelkova", "pine", "beech")));
    const scene::ExpandResult unkeyed = scene::expandScene(load(twoSpecies("zelkova", "pine")));
    ASSERT_EQ(before.trees.size(), 60u);
    ASSERT_EQ(renamed.trees.size(), 60u);
    size_t variants = 0, differs = 0;
    for (size_t i = 0; i < before.trees.size(); ++i) {
        const scene::ExpandedTree &a = before.trees[i], &b = renamed.trees[i], &c = unkeyed.trees[i];
        EXPECT_EQ(b.species, a.species == "beech" ? "zelkova" : a.species);
        EXPECT_EQ(b.position, a.position);
        EXPECT_EQ(b.variant, a.variant);
        EXPECT_EQ(b.templateKey, a.templateKey);
        EXPECT_EQ(b.rotation, a.rotation);
        EXPECT_EQ(b.scale, a.scale);
        EXPECT_TRUE(growth::sameSpec(a.spec, b.spec)) << "tree " << a.id;
        variants += a.variant >= 0;
        differs += c.species != b.species || c.templateKey != b.templateKey;
    }
    EXPECT_GT(variants, 10u);
    EXPECT_GT(differs, 10u) << "without the seed name the rename would have changed trees";
}

} // namespace
