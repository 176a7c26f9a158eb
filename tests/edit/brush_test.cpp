// Brush strokes and single-tree placement as commands: replay, undo, ids, and what an edit of a painted
// tree does (scenes/README.md, "Painting" and "Edit scripts").
#include "edit_test_util.h"

#include "growth/scene/command_json.h"
#include "growth/scene/edit_history.h"
#include "growth/scene/paint.h"
#include "growth/scene/scene_save.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using sylva::edit_testing::grownHashes;

const char* kScene = R"({"format": "sylva-scene", "version": 2, "seed": 5,
 "terrain": {"size": [120, 120], "height": 6, "featureSize": 40},
 "species": [{"name": "a", "volumes": [{"height": [3, 4], "bottomWidth": [2, 3], "topWidth": [1, 2], "firstBuds": [4, 6], "secondBuds": [2, 3]}], "age": [0.4, 1]},
             {"name": "b", "variants": 2, "volumes": [{"height": 4, "bottomWidth": 3, "topWidth": 2, "firstBuds": [4, 6], "secondBuds": [2, 3]}]}],
 "trees": [{"id": 1, "position": [0, -10], "species": "a"},
           {"id": 2, "position": [10, 10], "volumes": [{"cb": [0, 0, 0], "ct": [0, 3, 0], "wb": 2, "wt": 1, "firstBuds": [3, 4]}]},
           {"id": 3, "position": [-10, 10], "sketch": {}}],
 "scatter": [{"count": 25, "firstId": 100, "area": {"center": [0, 0], "size": [100, 100]}, "minDistance": 6,
              "species": {"a": 1, "b": 1}}]})";

scene::Scene start()
{
    scene::LoadResult r = scene::parseScene(kScene, "mem.json");
    EXPECT_TRUE(r.scene) << (r.errors.empty() ? "" : scene::formatError(r.errors[0]));
    return r.scene ? *r.scene : scene::Scene{};
}

const char* kScript = R"({"format": "sylva-script", "version": 1, "commands": [
  {"op": "brushStroke", "stroke": {"kind": "paint", "path": [[-40, -30], [0, -20], [30, -35]], "radius": 9, "falloff": 0.4,
    "density": 250, "minDistance": 3, "species": {"a": 2, "b": 1}, "firstId": 10000, "seed": 7}},
  {"op": "brushStroke", "stroke": {"kind": "thin", "path": [[0, 0]], "radius": 25, "fraction": 0.4, "seed": 3}},
  {"op": "brushStroke", "stroke": {"kind": "reseed", "path": [[-20, 25]], "radius": 15, "seed": 9}},
  {"op": "placeTree", "tree": 1, "position": [2, -8], "rotation": 45}
]})";

scene::Script script(const scene::Scene& context)
{
    scene::ScriptLoadResult r = scene::parseScript(kScript, "script.json", context);
    EXPECT_TRUE(r.script) << (r.errors.empty() ? "" : scene::formatError(r.errors[0]));
    return r.script ? *r.script : scene::Script{};
}

void replay(scene::Scene& s, const scene::Script& sc)
{
    for (const scene::ScriptStep& step : sc.steps) {
        scene::ApplyResult r = scene::applyCommand(s, step.command, {.file = "script.json", .pointer = step.pointer});
        ASSERT_TRUE(r.ok) << scene::formatError(r.error);
    }
}

std::vector<scene::ExpandedTree> expanded(const scene::Scene& s)
{
    scene::ExpandResult e = scene::expandScene(s);
    EXPECT_TRUE(e.errors.empty()) << (e.errors.empty() ? "" : scene::formatError(e.errors[0]));
    return e.trees;
}

uint32_t firstPainted(const scene::Scene& s)
{
    for (const scene::ExpandedTree& t : expanded(s))
        if (t.id >= 10000)
            return t.id;
    ADD_FAILURE() << "no painted tree";
    return 0;
}

TEST(Brush, StrokesReplayedTwiceGiveIdenticalDocumentsAndHashes)
{
    scene::Scene a = start(), b = start();
    const scene::Script sc = script(a);
    ASSERT_EQ(sc.steps.size(), 4u);
    replay(a, sc);
    replay(b, sc);
    EXPECT_EQ(a, b);
    EXPECT_EQ(scene::serializeScene(a), scene::serializeScene(b));
    const auto ha = grownHashes(a), hb = grownHashes(b);
    EXPECT_EQ(ha, hb);
    EXPECT_GT(ha.size(), 40u);
    // The script writes back as it reads.
    scene::ScriptLoadResult again = scene::parseScript(scene::serializeScript(sc), "again.json", start());
    ASSERT_TRUE(again.script);
    EXPECT_EQ(*again.script, sc);
    // And the painted document saves and loads back equal.
    scene::LoadResult back = scene::parseScene(scene::serializeScene(a), "back.json");
    ASSERT_TRUE(back.scene) << scene::formatError(back.errors[0]);
    EXPECT_EQ(*back.scene, a);
}

TEST(Brush, EraseThenUndoRestoresEveryHash)
{
    scene::Scene s = start();
    replay(s, script(s));
    const scene::Scene before = s;
    const auto hashes = grownHashes(s);
    scene::EditHistory history;
    scene::Stroke erase;
    erase.kind = scene::StrokeKind::Erase;
    erase.path = {{-30, -25}, {20, -25}};
    erase.radius = 12;
    scene::ApplyResult r = history.apply(s, scene::BrushStroke{erase});
    ASSERT_TRUE(r.ok) << r.error.reason;
    EXPECT_TRUE(r.wholeScene);
    EXPECT_TRUE(r.touched.empty());
    const auto erased = grownHashes(s);
    EXPECT_LT(erased.size() + 5, hashes.size());
    std::vector<uint32_t> changed = scene::changedTrees(expanded(before), expanded(s));
    EXPECT_EQ(changed.size(), hashes.size() - erased.size()); // erasing only removes
    ASSERT_TRUE(history.undo(s).ok);
    EXPECT_EQ(s, before);
    EXPECT_EQ(grownHashes(s), hashes);
    ASSERT_TRUE(history.redo(s).ok);
    EXPECT_EQ(grownHashes(s), erased);
}

TEST(Brush, APaintStrokeNeedsFreeIdsAndValidValues)
{
    scene::Scene s = start();
    replay(s, script(s));
    const scene::Scene before = s;
    scene::Stroke p = std::get<scene::BrushStroke>(script(s).steps[0].command).stroke;
    p.firstId = 110; // inside the scatter's ids
    scene::ApplyResult r = scene::applyCommand(s, scene::BrushStroke{p});
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.reason.find("overlap those of /scatter/0"), std::string::npos) << r.error.reason;
    p.firstId = 10005; // inside the first stroke's
    EXPECT_NE(scene::applyCommand(s, scene::BrushStroke{p}).error.reason.find("overlap those of /paint/0"), std::string::npos);
    p.firstId = scene::nextFreeId(s);
    p.radius = std::nan("");
    r = scene::applyCommand(s, scene::BrushStroke{p}, {.file = "edit", .pointer = "/commands/0"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error.pointer, "/commands/0/stroke/radius");
    p.radius = 9;
    p.path = {{0, 0}, {500, 0}};
    EXPECT_EQ(scene::applyCommand(s, scene::BrushStroke{p}).error.pointer, "/stroke/path/1");
    EXPECT_EQ(s, before);
    p.path = {{0, 30}};
    EXPECT_TRUE(scene::applyCommand(s, scene::BrushStroke{p}).ok);
}

TEST(Brush, EditingOrDeletingAPaintedTreeChangesOnlyIt)
{
    scene::Scene s = start();
    replay(s, script(s));
    const uint32_t id = firstPainted(s);
    const auto hashes = grownHashes(s);
    scene::Scene edited = s;
    scene::ApplyResult r = scene::applyCommand(edited, scene::SetTreeSeed{id, 99});
    ASSERT_TRUE(r.ok) << r.error.reason;
    EXPECT_TRUE(std::binary_search(edited.paint[0].exclude.begin(), edited.paint[0].exclude.end(), id));
    auto after = grownHashes(edited);
    ASSERT_EQ(after.size(), hashes.size());
    for (const auto& [tid, h] : hashes)
        if (tid != id) {
            EXPECT_EQ(after.at(tid), h) << tid;
        } else {
            EXPECT_NE(after.at(tid), h);
        }
    scene::revert(edited, r.revert);
    EXPECT_EQ(edited, s);
    // Deleting: the stroke excludes it, nothing else moves.
    r = scene::applyCommand(edited, scene::DeleteTree{id});
    ASSERT_TRUE(r.ok) << r.error.reason;
    after = grownHashes(edited);
    EXPECT_EQ(after.size() + 1, hashes.size());
    EXPECT_FALSE(scene::hasTree(edited, id));
    EXPECT_TRUE(scene::idTaken(edited, id) == false); // excluded: an explicit tree may take the id
    for (const auto& [tid, h] : after)
        EXPECT_EQ(hashes.at(tid), h);
}

TEST(Brush, PlaceTreeMovesOneTreeOfEveryKind)
{
    scene::Scene s = start();
    replay(s, script(s));
    const uint32_t painted = firstPainted(s);
    for (uint32_t id : {1u, 2u, 100u, 101u, painted}) {
        if (!scene::hasTree(s, id))
            continue;
        scene::Scene moved = s;
        const std::vector<scene::ExpandedTree> before = expanded(s);
        scene::ApplyResult r = scene::applyCommand(moved, scene::PlaceTree{id, scene::Vec2{-45, 45}, 30.0, 1.2});
        ASSERT_TRUE(r.ok) << id << ": " << r.error.reason;
        EXPECT_EQ(r.touched, std::vector<uint32_t>{id});
        EXPECT_EQ(scene::changedTrees(before, expanded(moved)), std::vector<uint32_t>{id});
        scene::ExpandedTree t = scene::expandTree(moved, id).trees.at(0);
        EXPECT_EQ(t.position.x, -45);
        EXPECT_EQ(t.position.z, 45);
        EXPECT_EQ(t.scale, 1.2f);
        // The tree keeps its shape: a species tree stays one, with its seed.
        const scene::ExpandedTree& old = *std::find_if(before.begin(), before.end(), [&](auto& e) { return e.id == id; });
        if (old.variant < 0) {
            EXPECT_TRUE(growth::sameSpec(t.spec, old.spec)) << id;
        }
        scene::revert(moved, r.revert);
        EXPECT_EQ(moved, s);
    }
    EXPECT_FALSE(scene::applyCommand(s, scene::PlaceTree{1, scene::Vec2{500, 0}, {}, {}}).ok);
    EXPECT_FALSE(scene::applyCommand(s, scene::PlaceTree{1, {}, {}, {}}).ok);
}

TEST(Brush, DuplicatingWorksForEveryKindOfTree)
{
    scene::Scene s = start();
    replay(s, script(s));
    const uint32_t painted = firstPainted(s);
    uint32_t next = scene::nextFreeId(s);
    for (uint32_t id : {1u, 2u, 3u, 100u, painted}) {
        std::optional<scene::Tree> copy = scene::duplicateOf(s, id, next);
        ASSERT_TRUE(copy) << id;
        // Away from the strokes: a new explicit tree takes its room from painted trees near it.
        copy->position = {40 + 3.0 * double(next % 5), 50};
        scene::ApplyResult r = scene::applyCommand(s, scene::AddTree{*copy});
        ASSERT_TRUE(r.ok) << id << ": " << r.error.reason;
        scene::ExpandResult ea = scene::expandTree(s, id), eb = scene::expandTree(s, next);
        ASSERT_EQ(ea.trees.size(), 1u) << id << ": " << (ea.errors.empty() ? "" : ea.errors[0].reason);
        ASSERT_EQ(eb.trees.size(), 1u) << next << ": " << (eb.errors.empty() ? "" : eb.errors[0].reason);
        const scene::ExpandedTree& a = ea.trees[0];
        const scene::ExpandedTree& b = eb.trees[0];
        EXPECT_EQ(a.species, b.species);
        EXPECT_EQ(a.rotation, b.rotation);
        EXPECT_EQ(a.scale, b.scale);
        EXPECT_TRUE(growth::sameSpec(a.spec, b.spec)) << id;
        EXPECT_FALSE(scene::applyCommand(s, scene::AddTree{*copy}).ok); // the id is taken now
        ++next;
    }
    // An id inside a stroke's range is taken even where its dart found no room.
    scene::Tree t;
    t.id = 10000 + uint32_t(scene::paintDarts(s.paint[0])) - 1;
    t.position = {0, 0};
    t.species = "a";
    if (!scene::hasTree(s, t.id)) {
        EXPECT_FALSE(scene::applyCommand(s, scene::AddTree{t}).ok);
    }
}

} // namespace
