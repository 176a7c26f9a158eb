// Looks and seasons (scenes/README.md, "Looks and seasons"): a species' "look" and the scene's "season"
// load, save back as written, are refused with their pointer when bad, and change no tree.
#include "growth/scene/command_json.h"
#include "growth/scene/edit_command.h"
#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"
#include "growth/scene/scene_save.h"

#include <gtest/gtest.h>

#include <string>

namespace {

std::string sceneWith(const std::string& season, const std::string& look)
{
    return R"({"format": "sylva-scene", "version": 1, "seed": 7)" + season + R"(,
      "species": [{"name": "b", "volumes": [{"height": [4, 5], "bottomWidth": 2, "topWidth": 3}])" + look + R"(}],
      "trees": [{"id": 1, "position": [0, 0], "species": "b"}, {"id": 2, "position": [4, 0], "species": "b"}]})";
}

std::string firstError(const scene::LoadResult& r)
{
    return r.errors.empty() ? "" : scene::formatError(r.errors[0]);
}

TEST(Looks, LookAndSeasonRoundTrip)
{
    for (const char* look : {"broadleaf", "birch", "conifer", "poplar"}) {
        scene::LoadResult a = scene::parseScene(sceneWith(R"(, "season": 2.25)", std::string(R"(, "look": ")") + look + "\""), "mem.json");
        ASSERT_TRUE(a.scene) << firstError(a);
        ASSERT_TRUE(a.scene->species[0].look);
        EXPECT_EQ(scene::speciesLookName(*a.scene->species[0].look), look);
        EXPECT_EQ(a.scene->season, 2.25);
        std::string saved = scene::serializeScene(*a.scene);
        EXPECT_NE(saved.find(std::string("\"look\": \"") + look + "\""), std::string::npos) << saved;
        EXPECT_NE(saved.find("\"season\": 2.25"), std::string::npos) << saved;
        scene::LoadResult b = scene::parseScene(saved, "mem.json");
        ASSERT_TRUE(b.scene) << firstError(b);
        EXPECT_TRUE(*a.scene == *b.scene);
    }
    // Missing: no look (broadleaf) and no season (summer), and neither is written.
    scene::LoadResult plain = scene::parseScene(sceneWith("", ""), "mem.json");
    ASSERT_TRUE(plain.scene) << firstError(plain);
    EXPECT_FALSE(plain.scene->species[0].look);
    EXPECT_FALSE(plain.scene->season);
    std::string saved = scene::serializeScene(*plain.scene);
    EXPECT_EQ(saved.find("\"look\""), std::string::npos) << saved;
    EXPECT_EQ(saved.find("\"season\""), std::string::npos) << saved;
}

TEST(Looks, BadLooksAndSeasonsNameTheirPointer)
{
    struct Case {
        std::string season, look;
        const char* pointer;
        const char* reason;
    } cases[] = {
        {"", R"(, "look": "oak")", "/species/0/look", "expected \"broadleaf\", \"birch\", \"conifer\" or \"poplar\""},
        {"", R"(, "look": 3)", "/species/0/look", "string"},
        {R"(, "season": 3.5)", "", "/season", "[0, 3]"},
        {R"(, "season": -0.1)", "", "/season", "[0, 3]"},
        {R"(, "season": "autumn")", "", "/season", "number"},
        {R"(, "season": 1e400)", "", "", ""}, // not finite: refused by the JSON reader, wherever it points
    };
    for (const Case& c : cases) {
        scene::LoadResult r = scene::parseScene(sceneWith(c.season, c.look), "mem.json");
        EXPECT_FALSE(r.scene) << c.season << c.look;
        ASSERT_FALSE(r.errors.empty()) << c.season << c.look;
        if (*c.pointer) {
            EXPECT_EQ(r.errors[0].pointer, c.pointer) << firstError(r);
            EXPECT_NE(r.errors[0].reason.find(c.reason), std::string::npos) << firstError(r);
        }
        EXPECT_EQ(r.errors[0].file, "mem.json");
    }
}

// Looks are render-side: the expanded trees (their specs, which the tree hashes are of) are the same
// whatever the look and the season.
TEST(Looks, LookAndSeasonChangeNoTree)
{
    scene::LoadResult plain = scene::parseScene(sceneWith("", ""), "mem.json");
    scene::LoadResult looked = scene::parseScene(sceneWith(R"(, "season": 3)", R"(, "look": "birch")"), "mem.json");
    ASSERT_TRUE(plain.scene && looked.scene);
    scene::ExpandResult a = scene::expandScene(*plain.scene), b = scene::expandScene(*looked.scene);
    ASSERT_TRUE(a.errors.empty() && b.errors.empty());
    ASSERT_EQ(a.trees.size(), b.trees.size());
    EXPECT_TRUE(scene::changedTrees(a.trees, b.trees).empty());
}

// setSeason: a scene-wide edit that touches no tree, undone by its Restore step, refused out of range
// (the Document unchanged), and written to and read from scripts as it was given.
TEST(Looks, SetSeasonIsAnEditThatTouchesNoTree)
{
    scene::LoadResult loaded = scene::parseScene(sceneWith("", ""), "mem.json");
    ASSERT_TRUE(loaded.scene) << firstError(loaded);
    scene::Scene doc = *loaded.scene;
    const scene::Scene before = doc;
    scene::ApplyResult r = scene::applyCommand(doc, scene::SetSeason{2.5});
    ASSERT_TRUE(r.ok) << r.error.reason;
    EXPECT_TRUE(r.wholeScene);
    EXPECT_TRUE(r.touched.empty());
    EXPECT_EQ(doc.season, 2.5);
    scene::revert(doc, r.revert);
    EXPECT_TRUE(doc == before);
    for (double bad : {-0.5, 3.01}) {
        scene::ApplyResult refused = scene::applyCommand(doc, scene::SetSeason{bad});
        EXPECT_FALSE(refused.ok) << bad;
        EXPECT_EQ(refused.error.pointer, "/season");
        EXPECT_TRUE(doc == before);
    }
    scene::Script script;
    script.steps.push_back({scene::ScriptStep::Kind::Apply, scene::SetSeason{0.75}, ""});
    script.steps.push_back({scene::ScriptStep::Kind::Apply, scene::SetSeason{}, ""});
    scene::ScriptLoadResult back = scene::parseScript(scene::serializeScript(script), "s.json", doc);
    ASSERT_TRUE(back.script) << (back.errors.empty() ? "" : back.errors[0].reason);
    ASSERT_EQ(back.script->steps.size(), 2u);
    EXPECT_TRUE(back.script->steps[0].command == scene::Command(scene::SetSeason{0.75}));
    EXPECT_TRUE(back.script->steps[1].command == scene::Command(scene::SetSeason{}));
    scene::ScriptLoadResult badScript = scene::parseScript(
        R"({"format": "sylva-script", "version": 1, "commands": [{"op": "setSeason", "season": 7}]})", "s.json", doc);
    ASSERT_FALSE(badScript.errors.empty());
    EXPECT_EQ(badScript.errors[0].pointer, "/commands/0/season");
}

} // namespace
