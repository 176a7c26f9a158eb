// Every JSON file under scenes/ loads, and load -> save -> load gives an equal Document.
#include "scene_test_util.h"
#include "test_paths.h"

#include "growth/scene/scene_load.h"
#include "growth/scene/scene_save.h"

#include <gtest/gtest.h>

#include <vector>

namespace {

std::string errorsOf(const std::vector<scene::LoadError>& errors)
{
    std::string s;
    for (const scene::LoadError& e : errors)
        s += scene::formatError(e) + "\n";
    return s;
}

std::vector<std::filesystem::path> shippedFiles(const std::filesystem::path& root)
{
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
        if (entry.is_regular_file() && entry.path().extension() == ".json") {
            std::filesystem::path rel = std::filesystem::relative(entry.path(), root);
            if (*rel.begin() != "scripts") // edit scripts, not scenes: tests/edit checks them
                files.push_back(rel);
        }
    std::sort(files.begin(), files.end());
    return files;
}

bool isSpeciesFile(const std::filesystem::path& p)
{
    return scene_test::readBytes(p).find("\"sylva-species\"") != std::string::npos;
}

TEST(RoundTrip, ShippedScenesExist)
{
    std::vector<std::filesystem::path> files = shippedFiles(scene_test::sourceDir() / "scenes");
    std::vector<std::string> names;
    for (const auto& f : files)
        names.push_back(f.string());
    for (const char* expected : {"forest.json", "paper/fig3_two_line.json", "paper/fig4_independent.json",
                                 "paper/fig7_tropisms.json", "species/broadleaf.json", "species/conifer.json"})
        EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
}

// The scenes folder is copied, so presets resolve beside the saved copies exactly as beside the originals.
TEST(RoundTrip, EveryShippedFileSurvivesLoadSaveLoad)
{
    scene_test::TempDir tmp;
    const std::filesystem::path copy = tmp.path() / "scenes";
    std::filesystem::copy(scene_test::sourceDir() / "scenes", copy, std::filesystem::copy_options::recursive);
    std::vector<std::filesystem::path> files = shippedFiles(copy);
    ASSERT_GE(files.size(), 5u);
    for (const std::filesystem::path& rel : files) {
        SCOPED_TRACE(rel.string());
        const std::filesystem::path original = scene_test::sourceDir() / "scenes" / rel;
        const std::filesystem::path saved = copy / rel;
        if (isSpeciesFile(original)) {
            scene::SpeciesLoadResult a = scene::loadSpeciesFile(original);
            ASSERT_TRUE(a.species) << errorsOf(a.errors);
            std::string text = scene::serializeSpeciesFile(*a.species);
            EXPECT_EQ(text, scene::serializeSpeciesFile(*a.species));
            scene::SpeciesLoadResult b = scene::parseSpeciesFile(text, saved.string());
            ASSERT_TRUE(b.species) << errorsOf(b.errors);
            EXPECT_TRUE(*a.species == *b.species);
            continue;
        }
        scene::LoadResult a = scene::loadScene(original);
        ASSERT_TRUE(a.scene) << errorsOf(a.errors);
        ASSERT_TRUE(scene::saveScene(*a.scene, saved).ok);
        const std::string firstBytes = scene_test::readBytes(saved);
        scene::LoadResult b = scene::loadScene(saved);
        ASSERT_TRUE(b.scene) << errorsOf(b.errors) << firstBytes;
        EXPECT_TRUE(*a.scene == *b.scene) << firstBytes;
        // Saving the reloaded Document again gives the same bytes.
        ASSERT_TRUE(scene::saveScene(*b.scene, saved).ok);
        EXPECT_EQ(scene_test::readBytes(saved), firstBytes);
        EXPECT_EQ(scene::serializeScene(*a.scene), firstBytes);
    }
}

TEST(RoundTrip, PresetsAreSavedAsReferences)
{
    scene::LoadResult r = scene::loadScene(scene_test::sourceDir() / "scenes/forest.json");
    ASSERT_TRUE(r.scene) << errorsOf(r.errors);
    ASSERT_FALSE(r.scene->species.empty());
    ASSERT_TRUE(r.scene->species[0].preset);
    EXPECT_FALSE(r.scene->species[0].volumes.empty()); // the preset's content is loaded
    std::string text = scene::serializeScene(*r.scene);
    EXPECT_NE(text.find("\"preset\": \"species/broadleaf.json\""), std::string::npos) << text;
    EXPECT_EQ(text.find("\"stackCount\""), std::string::npos) << text; // not the content
}

TEST(RoundTrip, OnlyNonDefaultGrowthParametersAreWritten)
{
    scene::Scene s;
    scene::Tree t;
    t.id = 3;
    scene::Volume v;
    v.shape = scene::Frustum{{0, 0, 0}, {0, 4, 0}, 3, 1};
    v.params.gravitropism = {-0.5, -0.5};
    t.volumes.push_back(v);
    s.trees.push_back(t);
    std::string text = scene::serializeScene(s);
    EXPECT_NE(text.find("\"gravitropism\": -0.5"), std::string::npos) << text;
    EXPECT_EQ(text.find("phototropism"), std::string::npos) << text;
    EXPECT_EQ(text.find("leaves"), std::string::npos) << text;
    scene::LoadResult r = scene::parseScene(text, "mem.json");
    ASSERT_TRUE(r.scene) << errorsOf(r.errors) << text;
    EXPECT_TRUE(*r.scene == s);
}

TEST(RoundTrip, AwkwardNumbersSurvive)
{
    scene::Scene s;
    s.seed = 18446744073709551615ull;
    s.light.direction = {0.1, 0.7, 0.3}; // normalized on load, then stable
    s.terrain.size = {1e5, 0.1 + 0.2};
    s.terrain.seed = 0;
    scene::Camera c;
    c.name = "caf\xc3\xa9 \"quoted\"";
    c.position = {1e-300, -0.0, 123456.789012345678};
    c.fovY = 179 - 1e-9;
    s.cameras.push_back(c);
    scene::LoadResult a = scene::parseScene(scene::serializeScene(s), "mem.json");
    ASSERT_TRUE(a.scene) << errorsOf(a.errors);
    EXPECT_EQ(a.scene->seed, s.seed);
    EXPECT_EQ(a.scene->cameras, s.cameras);
    EXPECT_EQ(a.scene->terrain, s.terrain);
    scene::LoadResult b = scene::parseScene(scene::serializeScene(*a.scene), "mem.json");
    ASSERT_TRUE(b.scene);
    EXPECT_TRUE(*a.scene == *b.scene);
}

TEST(RoundTrip, VolumeFormAndOptionalFieldsAreKept)
{
    const char* text = R"({"format": "sylva-scene", "version": 1,
      "trees": [{"id": 9, "position": [1, 2], "seed": 0, "rotation": 0, "volumes": [
        {"lines": {"bottom": [[-2, 0, 0], [2, 0, 0]], "top": [[-1, 5, 0], [1, 5, 0]], "planeNormal": [0, 0, 1]}},
        {"name": "side", "kind": "independent", "parent": 0, "attach": [0, 2, 0],
         "cb": [0, 2, 0], "ct": [2, 4, 0], "wb": 1, "wt": [0.5][0]}]}]})";
    scene::LoadResult bad = scene::parseScene(text, "mem.json"); // "[0.5][0]" is not JSON
    EXPECT_FALSE(bad.scene);
    std::string fixed = text;
    fixed.replace(fixed.find("[0.5][0]"), 8, "0.5");
    scene::LoadResult a = scene::parseScene(fixed, "mem.json");
    ASSERT_TRUE(a.scene) << errorsOf(a.errors);
    const scene::Tree& t = a.scene->trees[0];
    EXPECT_TRUE(std::holds_alternative<scene::Lines>(t.volumes[0].shape));
    EXPECT_TRUE(std::holds_alternative<scene::Frustum>(t.volumes[1].shape));
    EXPECT_EQ(t.seed, 0u);
    EXPECT_EQ(t.rotation, 0.0);
    std::string saved = scene::serializeScene(*a.scene);
    EXPECT_NE(saved.find("\"seed\": 0"), std::string::npos) << saved;
    EXPECT_NE(saved.find("\"rotation\": 0"), std::string::npos) << saved;
    scene::LoadResult b = scene::parseScene(saved, "mem.json");
    ASSERT_TRUE(b.scene) << errorsOf(b.errors);
    EXPECT_TRUE(*a.scene == *b.scene);
}

} // namespace
