// The understory commands (setUnderstoryLayer, deleteUnderstoryLayer, understoryStroke): scene-wide,
// no tree changes, undo and redo restore the Document and the placed tufts, bad values and bounds are
// refused with their pointers and leave the Document, and scripts read and write them.
#include "growth/scene/command_json.h"
#include "growth/scene/edit_history.h"
#include "growth/scene/understory.h"

#include "edit_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using sylva::edit_testing::grownHashes;
using sylva::edit_testing::loadFile;

// The default forest with fewer scattered trees, its 200 x 200 m terrain.
scene::Scene forest()
{
    scene::Scene s = loadFile("scenes/forest.json");
    s.scatter[0].count = 30;
    return s;
}

scene::UnderstoryLayer grass()
{
    scene::UnderstoryLayer l;
    l.name = "grass";
    l.density = 2;
    l.patchSize = 14;
    return l;
}

scene::UnderstoryStroke stroke(const std::string& layer, bool remove, std::vector<std::array<double, 2>> path,
                               double radius)
{
    scene::UnderstoryStroke c;
    c.layer = layer;
    c.stroke.remove = remove;
    c.stroke.path = std::move(path);
    c.stroke.radius = radius;
    return c;
}

// Placed tufts, comparable: every field of every tuft.
std::vector<std::array<float, 7>> tufts(const scene::Scene& s)
{
    std::vector<std::array<float, 7>> out;
    for (const scene::Tuft& t : scene::placeUnderstory(s, {}))
        out.push_back({t.x, t.y, t.z, t.height, t.rotation, float(t.layer), float(t.variant)});
    return out;
}

TEST(UnderstoryCommand, SetLayerAddsThenReplacesAndUndoRestoresTheDocument)
{
    scene::Scene s = forest();
    const scene::Scene before = s;
    scene::EditHistory history;
    scene::ApplyResult r = history.apply(s, scene::SetUnderstoryLayer{grass()});
    ASSERT_TRUE(r.ok) << scene::formatError(r.error);
    EXPECT_TRUE(r.wholeScene);
    EXPECT_TRUE(r.touched.empty());
    ASSERT_EQ(s.understory.size(), 1u);
    EXPECT_EQ(s.understory[0], grass());
    const scene::Scene added = s;
    const auto placed = tufts(s);
    EXPECT_GT(placed.size(), 10000u);
    // A second layer, then the first replaced in its place.
    scene::UnderstoryLayer shrubs;
    shrubs.name = "shrubs";
    shrubs.kind = scene::CoverKind::Shrub;
    shrubs.density = 0.1;
    ASSERT_TRUE(history.apply(s, scene::SetUnderstoryLayer{shrubs}).ok);
    scene::UnderstoryLayer sparse = grass();
    sparse.cover = 0.3;
    ASSERT_TRUE(history.apply(s, scene::SetUnderstoryLayer{sparse}).ok);
    ASSERT_EQ(s.understory.size(), 2u);
    EXPECT_EQ(s.understory[0], sparse);
    EXPECT_EQ(s.understory[1], shrubs);
    EXPECT_EQ(s.trees, before.trees); // no tree is touched
    // Undo step by step, then redo.
    ASSERT_TRUE(history.undo(s).ok);
    ASSERT_TRUE(history.undo(s).ok);
    EXPECT_EQ(s, added);
    EXPECT_EQ(tufts(s), placed);
    ASSERT_TRUE(history.undo(s).ok);
    EXPECT_EQ(s, before);
    ASSERT_TRUE(history.redo(s).ok);
    EXPECT_EQ(s, added);
    EXPECT_EQ(grownHashes(s), grownHashes(before));
}

TEST(UnderstoryCommand, DeleteAndUndoKeepTheLayersOrder)
{
    scene::Scene s = forest();
    for (const char* name : {"a", "b", "c"}) {
        scene::UnderstoryLayer l = grass();
        l.name = name;
        l.density = 0.5;
        ASSERT_TRUE(scene::applyCommand(s, scene::SetUnderstoryLayer{l}).ok);
    }
    const scene::Scene three = s;
    scene::EditHistory history;
    ASSERT_TRUE(history.apply(s, scene::DeleteUnderstoryLayer{"b"}).ok);
    ASSERT_EQ(s.understory.size(), 2u);
    EXPECT_EQ(s.understory[1].name, "c");
    ASSERT_TRUE(history.undo(s).ok);
    EXPECT_EQ(s, three);
    scene::ApplyResult r = scene::applyCommand(s, scene::DeleteUnderstoryLayer{"moss"}, {.file = "e", .pointer = "/c/4"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error.pointer, "/c/4/name");
    EXPECT_EQ(r.error.reason, "no understory layer named \"moss\"");
    EXPECT_EQ(s, three);
}

TEST(UnderstoryCommand, AStrokeChangesTheTuftsUnderItAndUndoGivesTheSameTufts)
{
    scene::Scene s = forest();
    ASSERT_TRUE(scene::applyCommand(s, scene::SetUnderstoryLayer{grass()}).ok);
    const scene::Scene before = s;
    const auto placed = tufts(s);
    auto near = [](const std::vector<std::array<float, 7>>& ts) {
        size_t n = 0;
        for (const auto& t : ts)
            n += std::hypot(double(t[0]) - 10, double(t[2]) - 20) < 3.5;
        return n;
    };
    ASSERT_GT(near(placed), 0u);
    scene::EditHistory history;
    scene::ApplyResult r = history.apply(s, stroke("grass", true, {{10, 20}, {10.5, 20}}, 8));
    ASSERT_TRUE(r.ok) << scene::formatError(r.error);
    EXPECT_TRUE(r.wholeScene);
    ASSERT_EQ(s.understory[0].strokes.size(), 1u);
    const auto removed = tufts(s);
    EXPECT_EQ(near(removed), 0u); // within the stroke's core (radius 8, falloff 0.5: 4 m)
    EXPECT_LT(removed.size(), placed.size());
    ASSERT_TRUE(history.undo(s).ok);
    EXPECT_EQ(s, before);
    EXPECT_EQ(tufts(s), placed);
    ASSERT_TRUE(history.redo(s).ok);
    EXPECT_EQ(tufts(s), removed);
    // Painting a layer that grows nowhere else.
    scene::UnderstoryLayer painted = grass();
    painted.name = "painted";
    painted.cover = 0;
    ASSERT_TRUE(history.apply(s, scene::SetUnderstoryLayer{painted}).ok);
    const size_t without = tufts(s).size();
    ASSERT_TRUE(history.apply(s, stroke("painted", false, {{-30, -30}}, 4)).ok);
    EXPECT_GT(tufts(s).size(), without);
}

TEST(UnderstoryCommand, BadValuesAndBoundsAreRefusedAndLeaveTheDocument)
{
    scene::Scene s = forest();
    ASSERT_TRUE(scene::applyCommand(s, scene::SetUnderstoryLayer{grass()}).ok);
    const scene::Scene before = s;
    const scene::ApplyOptions at{.file = "e.json", .pointer = "/commands/1"};
    auto error = [&](const scene::Command& c) {
        scene::ApplyResult r = scene::applyCommand(s, c, at);
        EXPECT_FALSE(r.ok);
        EXPECT_TRUE(r.revert.steps.empty());
        EXPECT_EQ(s, before);
        return r.error.pointer + ": " + r.error.reason;
    };
    scene::UnderstoryLayer l = grass();
    l.density = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(error(scene::SetUnderstoryLayer{l}), "/commands/1/layer/density: must be in (0, 100], got nan");
    l = grass();
    l.name = "tall grass";
    EXPECT_EQ(error(scene::SetUnderstoryLayer{l}),
              "/commands/1/layer/name: layer names are 1-64 characters of A-Z a-z 0-9 _ -, got \"tall grass\"");
    l = grass();
    l.height = {0.5, 0.2};
    EXPECT_NE(error(scene::SetUnderstoryLayer{l}).find("/commands/1/layer/height"), std::string::npos);
    // 200 x 200 m at 26 tufts a square metre is 1,040,000 tufts.
    l = grass();
    l.density = 26;
    EXPECT_EQ(error(scene::SetUnderstoryLayer{l}),
              "/commands/1/layer/density: the layers' densities over the 200 x 200 m terrain allow 1040000 tufts, "
              "more than the 1000000 the understory may hold");
    EXPECT_EQ(error(stroke("moss", false, {{0, 0}}, 2)), "/commands/1/layer: no understory layer named \"moss\"");
    EXPECT_EQ(error(stroke("grass", false, {{0, 0}}, 0)), "/commands/1/stroke/radius: must be in (0, 10000], got 0");
    EXPECT_EQ(error(stroke("grass", false, {}, 2)), "/commands/1/stroke/path: a stroke's path has 1 to 4096 points, got 0");
    scene::UnderstoryStroke far = stroke("grass", false, {{0, 2e6}}, 2);
    EXPECT_EQ(error(far), "/commands/1/stroke/path/0/1: must be in [-1000000, 1000000], got 2000000");
    // The most strokes a layer holds, and the most layers.
    s.understory[0].strokes.assign(scene::kMaxStrokes, stroke("grass", false, {{0, 0}}, 1).stroke);
    scene::ApplyResult r = scene::applyCommand(s, stroke("grass", false, {{0, 0}}, 1));
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error.reason, "layer \"grass\" has 4096 strokes, the most a layer may have");
    s = before;
    for (size_t i = 1; i < scene::kMaxUnderstoryLayers; ++i) {
        l = grass();
        l.name = "g" + std::to_string(i);
        l.density = 0.001;
        ASSERT_TRUE(scene::applyCommand(s, scene::SetUnderstoryLayer{l}).ok);
    }
    l.name = "onemore";
    r = scene::applyCommand(s, scene::SetUnderstoryLayer{l});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error.reason, "the understory has 64 layers, the most it may have");
    // A terrain resize that would let the layers hold too many tufts.
    s = before;
    scene::SetTerrain resize;
    resize.size = scene::Vec2{800, 800};
    r = scene::applyCommand(s, resize);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error.pointer, "/size");
    EXPECT_NE(r.error.reason.find("1280000 tufts"), std::string::npos) << r.error.reason;
    EXPECT_EQ(s, before);
}

TEST(UnderstoryCommand, ScriptsReadAndWriteTheUnderstoryCommands)
{
    const scene::Scene context = forest();
    const std::string text = R"({"format": "sylva-script", "version": 1, "commands": [
      {"op": "setUnderstoryLayer", "layer": {"name": "grass", "kind": "grass", "density": 3, "height": [0.2, 0.4],
       "color": [0.1, 0.3, 0.05], "seed": 5, "strokes": [{"mode": "add", "path": [[0, 0]], "radius": 2}]}},
      {"op": "understoryStroke", "layer": "grass", "stroke": {"mode": "remove", "path": [[1, 2], [3, 4]], "radius": 5, "falloff": 0.25}},
      {"op": "deleteUnderstoryLayer", "name": "grass"},
      {"op": "undo"}
    ]})";
    scene::ScriptLoadResult loaded = scene::parseScript(text, "s.json", context);
    ASSERT_TRUE(loaded.script) << scene::formatError(loaded.errors[0]);
    ASSERT_EQ(loaded.script->steps.size(), 4u);
    const auto& set = std::get<scene::SetUnderstoryLayer>(loaded.script->steps[0].command);
    EXPECT_EQ(set.layer.density, 3);
    EXPECT_EQ(set.layer.seed, 5u);
    ASSERT_EQ(set.layer.strokes.size(), 1u);
    const auto& st = std::get<scene::UnderstoryStroke>(loaded.script->steps[1].command);
    EXPECT_TRUE(st.stroke.remove);
    EXPECT_EQ(st.stroke.falloff, 0.25);
    EXPECT_EQ(std::get<scene::DeleteUnderstoryLayer>(loaded.script->steps[2].command).name, "grass");
    for (size_t i = 0; i < 3; ++i)
        EXPECT_FALSE(scene::commandTree(loaded.script->steps[i].command));
    EXPECT_EQ(scene::commandName(loaded.script->steps[1].command), std::string("understoryStroke"));
    scene::ScriptLoadResult again = scene::parseScript(scene::serializeScript(*loaded.script), "s.json", context);
    ASSERT_TRUE(again.script);
    EXPECT_EQ(*again.script, *loaded.script);
    // Applied in order: the layer, its second stroke, deleted, and the undo brings it back.
    scene::Scene s = context;
    scene::EditHistory history;
    for (const scene::ScriptStep& step : loaded.script->steps)
        ASSERT_TRUE(step.kind == scene::ScriptStep::Kind::Undo ? history.undo(s).ok : history.apply(s, step.command).ok);
    ASSERT_EQ(s.understory.size(), 1u);
    EXPECT_EQ(s.understory[0].strokes.size(), 2u);

    auto firstError = [&](const std::string& command) {
        scene::ScriptLoadResult r = scene::parseScript(
            R"({"format": "sylva-script", "version": 1, "commands": [)" + command + "]}", "s.json", context);
        return r.errors.empty() ? std::string("(loads)") : r.errors[0].pointer + ": " + r.errors[0].reason;
    };
    EXPECT_EQ(firstError(R"({"op": "setUnderstoryLayer"})"), "/commands/0/layer: required");
    EXPECT_EQ(firstError(R"({"op": "setUnderstoryLayer", "layer": {"name": "g", "kind": "moss"}})"),
              "/commands/0/layer/kind: must be \"grass\" or \"shrub\", got \"moss\"");
    EXPECT_EQ(firstError(R"({"op": "setUnderstoryLayer", "layer": {"name": "g", "kind": "grass", "shade": 2}})"),
              "/commands/0/layer/shade: must be in [0, 1], got 2");
    EXPECT_EQ(firstError(R"({"op": "deleteUnderstoryLayer", "name": ""})"),
              "/commands/0/name: layer names are 1-64 characters of A-Z a-z 0-9 _ -, got \"\"");
    EXPECT_EQ(firstError(R"({"op": "understoryStroke", "layer": "g", "stroke": {"mode": "paint", "path": [[0, 0]], "radius": 1}})"),
              "/commands/0/stroke/mode: must be \"add\" or \"remove\", got \"paint\"");
    EXPECT_EQ(firstError(R"({"op": "understoryStroke", "layer": "g", "stroke": {"mode": "add", "path": [[0, 0]], "radius": 1}, "edit": 1})"),
              "/commands/0/edit: unknown key \"edit\"");
}

} // namespace
