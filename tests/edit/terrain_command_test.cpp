// The terrain commands (setTerrain, terrainStroke): scene-wide, trees stay on the ground, undo restores
// the Document and every tree, resizes that would strand a tree or a scatter are refused, and scripts.
#include "growth/scene/command_json.h"
#include "growth/scene/edit_history.h"
#include "growth/scene/expand.h"
#include "growth/scene/terrain.h"

#include "growth/sketch/sketch_camera.h"

#include "edit_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using sylva::edit_testing::loadFile;

// The default forest with fewer scattered trees (its species presets, two explicit trees).
scene::Scene forest()
{
    scene::Scene s = loadFile("scenes/forest.json");
    s.scatter[0].count = 60;
    return s;
}

scene::TerrainStroke stroke(scene::TerrainEditKind kind, std::vector<scene::Vec2> path, double radius, double strength)
{
    scene::TerrainStroke c;
    c.edit.kind = kind;
    c.edit.path = std::move(path);
    c.edit.radius = radius;
    c.edit.strength = strength;
    return c;
}

// Every expanded tree stands on the scene's ground.
void expectOnTheGround(const scene::Scene& s)
{
    scene::ExpandResult e = scene::expandScene(s);
    ASSERT_TRUE(e.errors.empty());
    for (const scene::ExpandedTree& t : e.trees)
        EXPECT_EQ(float(t.position.y), scene::terrainHeight(s, float(t.position.x), float(t.position.z))) << t.id;
}

TEST(TerrainCommand, AStrokeRaisesTheGroundAndTheTreesOnItAndUndoPutsThemBack)
{
    scene::Scene s = forest();
    const scene::Scene before = s;
    const scene::ExpandResult was = scene::expandScene(s);
    scene::EditHistory history;
    // Through tree 1 at (6, -84).
    scene::ApplyResult r = history.apply(s, stroke(scene::TerrainEditKind::Raise, {{-4, -84}, {16, -84}}, 6, 2.5));
    ASSERT_TRUE(r.ok) << scene::formatError(r.error);
    EXPECT_TRUE(r.wholeScene);
    EXPECT_TRUE(r.touched.empty());
    ASSERT_EQ(s.terrain.edits.size(), 1u);
    expectOnTheGround(s);
    scene::ExpandResult now = scene::expandScene(s);
    std::vector<uint32_t> changed = scene::changedTrees(was.trees, now.trees);
    EXPECT_NE(std::find(changed.begin(), changed.end(), 1u), changed.end());
    EXPECT_LT(changed.size(), was.trees.size() / 4); // the rest of the forest stands where it stood
    EXPECT_NEAR(now.trees[0].position.y - was.trees[0].position.y, 2.5, 1e-3);
    // Undo: the Document and every tree as they were; redo: the stroke again.
    ASSERT_TRUE(history.undo(s).ok);
    EXPECT_EQ(s, before);
    scene::ExpandResult undone = scene::expandScene(s);
    ASSERT_EQ(undone.trees.size(), was.trees.size());
    for (size_t k = 0; k < was.trees.size(); ++k)
        EXPECT_EQ(undone.trees[k].position, was.trees[k].position);
    ASSERT_TRUE(history.redo(s).ok);
    EXPECT_EQ(scene::expandScene(s).trees[0].position, now.trees[0].position);
}

TEST(TerrainCommand, SetTerrainChangesTheNoiseAndTheTreesFollow)
{
    scene::Scene s = forest();
    const scene::Scene before = s;
    scene::EditHistory history;
    scene::SetTerrain c;
    c.height = 12;
    c.seed = 99;
    ASSERT_TRUE(history.apply(s, c).ok);
    EXPECT_EQ(s.terrain.height, 12);
    EXPECT_EQ(s.terrain.seed, 99u);
    EXPECT_EQ(s.terrain.size, before.terrain.size); // what was not given stays
    expectOnTheGround(s);
    ASSERT_TRUE(history.undo(s).ok);
    EXPECT_EQ(s, before);
    // A resize that keeps every tree on the terrain; edits are kept and stay where they were.
    ASSERT_TRUE(history.apply(s, stroke(scene::TerrainEditKind::Smooth, {{0, 0}, {50, 50}}, 10, 1)).ok);
    scene::SetTerrain grow;
    grow.size = scene::Vec2{300, 260};
    ASSERT_TRUE(history.apply(s, grow).ok);
    EXPECT_EQ(s.terrain.edits.size(), 1u);
    expectOnTheGround(s);
    ASSERT_TRUE(history.undo(s).ok);
    ASSERT_TRUE(history.undo(s).ok);
    EXPECT_EQ(s, before);
}

TEST(TerrainCommand, AResizeThatStrandsATreeOrAScatterIsRefused)
{
    scene::Scene s = forest();
    const scene::Scene before = s;
    scene::SetTerrain c;
    c.size = scene::Vec2{160, 200}; // tree 1 stands at x = 6: fine; the scatter's 170 m area is not
    scene::ApplyResult r = scene::applyCommand(s, c, {.file = "edit.json", .pointer = "/commands/0"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error.pointer, "/commands/0/size");
    EXPECT_EQ(r.error.reason, "on the 160 x 200 m terrain /scatter/0/area would be invalid: the area must lie on the "
                              "160 x 200 m terrain");
    EXPECT_EQ(s, before);
    c.size = scene::Vec2{200, 160}; // tree 1 at z = -84 falls off first
    r = scene::applyCommand(s, c, {.file = "edit.json", .pointer = "/commands/0"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error.reason, "tree 1 at (6, -84) would be off the 200 x 160 m terrain: move or delete it first");
    EXPECT_EQ(s, before);
    // A scatter over the whole terrain that no longer fits its count.
    s.scatter[0].area.reset();
    s.trees.clear();
    s.scatter[0].count = 1000;
    const scene::Scene whole = s;
    c.size = scene::Vec2{120, 120};
    r = scene::applyCommand(s, c);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.reason.find("/scatter/0/count"), std::string::npos) << r.error.reason;
    EXPECT_EQ(s, whole);
}

TEST(TerrainCommand, BadValuesAreRefusedAndLeaveTheDocument)
{
    scene::Scene s = forest();
    const scene::Scene before = s;
    scene::TerrainStroke bad = stroke(scene::TerrainEditKind::Raise, {{0, 0}}, std::numeric_limits<double>::quiet_NaN(), 1);
    scene::ApplyResult r = scene::applyCommand(s, bad, {.file = "e", .pointer = "/c"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error.pointer, "/c/edit/radius");
    EXPECT_EQ(s, before);
    bad = stroke(scene::TerrainEditKind::Smooth, {{0, 0}}, 5, 3);
    EXPECT_EQ(scene::applyCommand(s, bad).error.pointer, "/edit/strength");
    bad = stroke(scene::TerrainEditKind::Raise, {}, 5, 1);
    EXPECT_EQ(scene::applyCommand(s, bad).error.pointer, "/edit/path");
    scene::SetTerrain c;
    c.featureSize = -1;
    EXPECT_EQ(scene::applyCommand(s, c).error.pointer, "/featureSize");
    c = {};
    EXPECT_EQ(scene::applyCommand(s, c).error.reason, "names no terrain field to set");
    c.resolution = std::numeric_limits<double>::infinity();
    EXPECT_EQ(scene::applyCommand(s, c).error.pointer, "/resolution");
    EXPECT_EQ(s, before);
    // The most edits a terrain holds.
    s.terrain.edits.assign(1000, stroke(scene::TerrainEditKind::Raise, {{0, 0}}, 1, 0.1).edit);
    r = scene::applyCommand(s, stroke(scene::TerrainEditKind::Raise, {{0, 0}}, 1, 0.1));
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error.reason, "the terrain has 1000 edits, the most it may have");
}

TEST(TerrainCommand, ASketchedTreesCameraStandsOnTheEditedGround)
{
    scene::Scene s = forest();
    scene::AddTree add;
    add.tree.id = 5;
    add.tree.position = {20, 20};
    add.tree.rotation = 40;
    add.tree.sketch = sketch::SketchTree{};
    ASSERT_TRUE(scene::applyCommand(s, add).ok);
    ASSERT_TRUE(scene::applyCommand(s, stroke(scene::TerrainEditKind::Raise, {{20, 20}}, 8, 3)).ok);
    scene::ExpandResult e = scene::expandTree(s, 5);
    ASSERT_EQ(e.trees.size(), 1u);
    sketch::SketchCamera world;
    world.position = {20, 10, 0};
    world.target = {20, 4, 20};
    sketch::SketchCamera local = scene::treeLocalSketchCamera(s, s.trees.back(), world);
    sketch::SketchCamera expected = sketch::treeLocalCamera(world, e.trees[0].position, double(e.trees[0].rotation));
    EXPECT_EQ(local.position, expected.position);
    EXPECT_EQ(local.target, expected.target);
}

TEST(TerrainCommand, ScriptsReadAndWriteTheTerrainCommands)
{
    const scene::Scene context = forest();
    const std::string text = R"({"format": "sylva-script", "version": 1, "commands": [
      {"op": "setTerrain", "size": [220, 210], "height": 4, "featureSize": 30, "resolution": 0.5, "seed": 7},
      {"op": "terrainStroke", "edit": {"kind": "flatten", "path": [[0, 0], [10, 2]], "radius": 6, "strength": 0.5, "falloff": 0}},
      {"op": "undo"}
    ]})";
    scene::ScriptLoadResult loaded = scene::parseScript(text, "s.json", context);
    ASSERT_TRUE(loaded.script) << scene::formatError(loaded.errors[0]);
    ASSERT_EQ(loaded.script->steps.size(), 3u);
    const auto& set = std::get<scene::SetTerrain>(loaded.script->steps[0].command);
    EXPECT_EQ(set.size, (scene::Vec2{220, 210}));
    EXPECT_EQ(set.seed, 7u);
    const auto& st = std::get<scene::TerrainStroke>(loaded.script->steps[1].command);
    EXPECT_EQ(st.edit.kind, scene::TerrainEditKind::Flatten);
    EXPECT_EQ(st.edit.falloff, 0);
    EXPECT_EQ(scene::commandName(loaded.script->steps[1].command), std::string("terrainStroke"));
    EXPECT_FALSE(scene::commandTree(loaded.script->steps[0].command));
    scene::ScriptLoadResult again = scene::parseScript(scene::serializeScript(*loaded.script), "s.json", context);
    ASSERT_TRUE(again.script);
    EXPECT_EQ(*again.script, *loaded.script);

    auto firstError = [&](const std::string& command) {
        scene::ScriptLoadResult r = scene::parseScript(
            R"({"format": "sylva-script", "version": 1, "commands": [)" + command + "]}", "s.json", context);
        return r.errors.empty() ? std::string("(loads)") : r.errors[0].pointer + ": " + r.errors[0].reason;
    };
    EXPECT_EQ(firstError(R"({"op": "setTerrain"})"),
              "/commands/0: names no terrain field to set (size, height, featureSize, resolution or seed)");
    EXPECT_EQ(firstError(R"({"op": "setTerrain", "size": [0, 5]})"), "/commands/0/size/0: must be in (0, 100000], got 0");
    EXPECT_EQ(firstError(R"({"op": "setTerrain", "edits": []})"), "/commands/0/edits: unknown key \"edits\"");
    EXPECT_EQ(firstError(R"({"op": "terrainStroke"})"), "/commands/0/edit: required");
    EXPECT_EQ(firstError(R"({"op": "terrainStroke", "edit": {"kind": "raise", "path": [[0, 0]], "radius": 0}})"),
              "/commands/0/edit/radius: must be in (0, 1000], got 0");
}

} // namespace
