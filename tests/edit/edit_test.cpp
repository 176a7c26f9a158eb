// Edit commands, undo/redo, making scattered trees unique, expandTree and edit scripts.
#include "growth/scene/command_json.h"
#include "growth/scene/edit_history.h"
#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"
#include "growth/scene/scene_save.h"
#include "growth/tree_hash.h"

#include "edit_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <unistd.h>

namespace {

using sylva::edit_testing::grownHashes;
using sylva::edit_testing::loadFile;
using sylva::edit_testing::source;

scene::Scene parse(const std::string& text)
{
    scene::LoadResult r = scene::parseScene(text, "test.json");
    EXPECT_TRUE(r.scene) << (r.errors.empty() ? "" : scene::formatError(r.errors[0]));
    return r.scene ? *r.scene : scene::Scene{};
}

// A small forest: the default forest's species, 30 scattered trees and its two explicit species trees.
scene::Scene smallDefaultForest()
{
    scene::Scene s = loadFile("scenes/forest.json");
    s.scatter[0].count = 30;
    return s;
}

uint64_t grownHash(const scene::Scene& s, uint32_t id)
{
    scene::ExpandResult e = scene::expandTree(s, id);
    EXPECT_EQ(e.trees.size(), 1u);
    if (e.trees.empty())
        return 0;
    growth::TreeBuilder builder;
    growth::TreeResult result;
    builder.build(e.trees[0].spec, result);
    return growth::hashTree(result);
}

scene::ApplyResult apply(scene::Scene& s, const scene::Command& c)
{
    scene::ApplyResult r = scene::applyCommand(s, c, {.file = "edit", .pointer = "/c"});
    EXPECT_TRUE(r.ok) << scene::formatError(r.error);
    return r;
}

// Applies a command that must fail: the Document stays equal and the error says `reasonPart`.
void expectRejected(scene::Scene& s, const scene::Command& c, const std::string& pointer, const std::string& reasonPart)
{
    const scene::Scene before = s;
    scene::ApplyResult r = scene::applyCommand(s, c, {.file = "edit", .pointer = "/c"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(s, before);
    EXPECT_EQ(r.error.file, "edit");
    EXPECT_EQ(r.error.pointer, pointer);
    EXPECT_NE(r.error.reason.find(reasonPart), std::string::npos) << r.error.reason;
}

bool sameVolume(const growth::Volume& a, const growth::Volume& b)
{
    auto eq = [](glm::vec3 x, glm::vec3 y) { return std::memcmp(&x, &y, sizeof x) == 0; };
    const growth::VolumeParams &p = a.params, &q = b.params;
    return eq(a.cb, b.cb) && eq(a.ct, b.ct) && a.wb == b.wb && a.wt == b.wt && eq(a.axis, b.axis) &&
           a.height == b.height && eq(a.planeNormal, b.planeNormal) && a.lineTilt == b.lineTilt &&
           eq(a.slopeForce, b.slopeForce) && eq(a.offsetForce, b.offsetForce) && a.kind == b.kind &&
           a.parent == b.parent && eq(a.attach, b.attach) && p.firstBuds.min == q.firstBuds.min &&
           p.firstBuds.max == q.firstBuds.max && p.secondBuds.min == q.secondBuds.min &&
           p.secondBuds.max == q.secondBuds.max && p.branchAngleBottom == q.branchAngleBottom &&
           p.branchAngleTop == q.branchAngleTop && p.branchAngleJitter == q.branchAngleJitter &&
           p.phyllotaxis == q.phyllotaxis && p.azimuthJitter == q.azimuthJitter && p.crownStart == q.crownStart &&
           p.gravitropism == q.gravitropism && p.phototropism == q.phototropism && p.lengthRatio == q.lengthRatio &&
           p.maxLevel == q.maxLevel && p.slopeForce == q.slopeForce && p.tiltForce == q.tiltForce &&
           p.offsetForce == q.offsetForce && p.inclinationForce == q.inclinationForce && p.forceA0 == q.forceA0 &&
           p.forceA1 == q.forceA1 && p.leaves.perBranch == q.leaves.perBranch && p.leaves.size == q.leaves.size &&
           eq(p.leaves.color, q.leaves.color) && p.leaves.colorJitter == q.leaves.colorJitter;
}

// Everything but the variant and template key, which an edited tree gives up (it is unique now).
void expectSameTree(const scene::ExpandedTree& a, const scene::ExpandedTree& b, bool sameTemplate = true)
{
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.species, b.species);
    EXPECT_EQ(a.position.x, b.position.x);
    EXPECT_EQ(a.position.y, b.position.y);
    EXPECT_EQ(a.position.z, b.position.z);
    EXPECT_EQ(a.rotation, b.rotation);
    EXPECT_EQ(a.scale, b.scale);
    if (sameTemplate) {
        EXPECT_EQ(a.variant, b.variant);
        EXPECT_EQ(a.templateKey, b.templateKey);
    }
    EXPECT_EQ(a.spec.seed, b.spec.seed);
    EXPECT_EQ(a.spec.branchBudget, b.spec.branchBudget);
    EXPECT_EQ(a.spec.lightDirection, b.spec.lightDirection);
    ASSERT_EQ(a.spec.volumes.size(), b.spec.volumes.size());
    for (size_t i = 0; i < a.spec.volumes.size(); ++i)
        EXPECT_TRUE(sameVolume(a.spec.volumes[i], b.spec.volumes[i])) << "tree " << a.id << " volume " << i;
}

const scene::Tree& treeById(const scene::Scene& s, uint32_t id)
{
    for (const scene::Tree& t : s.trees)
        if (t.id == id)
            return t;
    ADD_FAILURE() << "no explicit tree " << id;
    static scene::Tree none;
    return none;
}

scene::Script parseScriptText(const std::string& text, const scene::Scene& context)
{
    scene::ScriptLoadResult r = scene::parseScript(text, "s.json", context);
    EXPECT_TRUE(r.script) << (r.errors.empty() ? "" : scene::formatError(r.errors[0]));
    return r.script ? *r.script : scene::Script{};
}

std::vector<scene::LoadError> scriptErrors(const std::string& commands, const scene::Scene& context)
{
    std::string text = R"({"format": "sylva-script", "version": 1, "commands": )" + commands + "}";
    return scene::parseScript(text, "s.json", context).errors;
}

// What `sylva replay` does with a script.
bool replay(scene::Scene& doc, const scene::Script& script, std::string& error)
{
    scene::EditHistory history;
    for (const scene::ScriptStep& step : script.steps) {
        scene::ApplyOptions where{.file = "s.json", .pointer = step.pointer};
        if (step.kind == scene::ScriptStep::Kind::Apply) {
            scene::ApplyResult r = history.apply(doc, step.command, where);
            if (!r.ok) {
                error = scene::formatError(r.error);
                return false;
            }
        } else {
            scene::HistoryStep r =
                step.kind == scene::ScriptStep::Kind::Undo ? history.undo(doc, where) : history.redo(doc, where);
            if (!r.ok) {
                error = scene::formatError(r.error);
                return false;
            }
        }
    }
    return true;
}

scene::Frustum frustum(scene::Vec3 cb, scene::Vec3 ct, double wb, double wt) { return {cb, ct, wb, wt}; }

const char* kTwoTrees = R"({"format": "sylva-scene", "version": 1, "seed": 5,
  "terrain": {"size": [60, 60]},
  "trees": [
    {"id": 3, "position": [0, 0], "volumes": [
      {"cb": [0, 0, 0], "ct": [0, 4, 0], "wb": 3, "wt": 2, "firstBuds": [6, 8]},
      {"parent": 0, "cb": [0, 4, 0], "ct": [0.5, 7, 0], "wb": 2.5, "wt": 1},
      {"kind": "independent", "parent": 0, "attach": [0, 2, 0], "cb": [0, 2, 0], "ct": [2, 4, 0], "wb": 1, "wt": 0.8},
      {"kind": "independent", "parent": 1, "attach": [0, 5, 0], "cb": [0, 5, 0], "ct": [-2, 6, 0], "wb": 1, "wt": 0.5},
      {"kind": "independent", "parent": 0, "attach": [0, 1, 0], "lines": {"bottom": [[-1, 1, 0], [1, 1, 0]],
        "top": [[-0.5, 3, 0], [0.5, 3, 0]], "planeNormal": [0, 0, 1]}}
    ]},
    {"id": 9, "position": [10, 0], "volumes": [{"cb": [0, 0, 0], "ct": [0, 3, 0], "wb": 2, "wt": 1}]}
  ]})";

// ---- one test per command: the Document changes exactly as intended ----

TEST(ApplyCommand, SetVolumeReplacesOnlyTheShape)
{
    scene::Scene s = parse(kTwoTrees);
    scene::Scene expected = s;
    expected.trees[0].volumes[1].shape = frustum({0, 4, 0}, {1, 8, 0}, 3, 1.5);
    scene::ApplyResult r = apply(s, scene::SetVolume{.tree = 3, .volume = 1, .shape = frustum({0, 4, 0}, {1, 8, 0}, 3, 1.5)});
    EXPECT_EQ(s, expected);
    EXPECT_EQ(r.touched, std::vector<uint32_t>{3});
    // The drawn form: the plane normal is normalized as the loader would.
    scene::Lines l{{{{-1, 0, 0}, {1, 0, 0}}}, {{{-1, 4, 0}, {1, 4, 0}}}, {0, 0, 2}};
    apply(s, scene::SetVolume{.tree = 3, .volume = 0, .shape = l});
    l.planeNormal = {0, 0, 1};
    EXPECT_EQ(std::get<scene::Lines>(s.trees[0].volumes[0].shape), l);
}

TEST(ApplyCommand, MoveVolumeTranslatesShapeAndAttachOnly)
{
    scene::Scene s = parse(kTwoTrees);
    scene::Scene expected = s;
    apply(s, scene::MoveVolume{.tree = 3, .volume = 2, .delta = {0, 1, 0.5}});
    apply(s, scene::MoveVolume{.tree = 3, .volume = 4, .delta = {0, 1, 0}});
    auto& f = std::get<scene::Frustum>(expected.trees[0].volumes[2].shape);
    f.cb = {0, 3, 0.5};
    f.ct = {2, 5, 0.5};
    expected.trees[0].volumes[2].attach = scene::Vec3{0, 3, 0.5};
    auto& l = std::get<scene::Lines>(expected.trees[0].volumes[4].shape);
    l.bottom = {{{-1, 2, 0}, {1, 2, 0}}};
    l.top = {{{-0.5, 4, 0}, {0.5, 4, 0}}};
    expected.trees[0].volumes[4].attach = scene::Vec3{0, 2, 0};
    EXPECT_EQ(s, expected);
}

TEST(ApplyCommand, SetVolumeParamsSetsOnlyTheNamedFields)
{
    scene::Scene s = parse(kTwoTrees);
    scene::Scene expected = s;
    scene::GrowthParams p;
    p.secondBuds = {2, 3};
    p.gravitropism = {-0.4, -0.4};
    p.branchAngle.top = 20;
    p.leaves.perBranch = 30;
    p.firstBuds = {1, 1}; // not named: must stay [6, 8]
    apply(s, scene::SetVolumeParams{.tree = 3, .volume = 0, .params = p,
                                    .fields = scene::ParamField::SecondBuds | scene::ParamField::Gravitropism |
                                              scene::ParamField::BranchAngleTop | scene::ParamField::LeavesPerBranch});
    scene::GrowthParams& e = expected.trees[0].volumes[0].params;
    e.secondBuds = {2, 3};
    e.gravitropism = {-0.4, -0.4};
    e.branchAngle.top = 20;
    e.leaves.perBranch = 30;
    EXPECT_EQ(s, expected);
    EXPECT_EQ(s.trees[0].volumes[0].params.firstBuds, (scene::IntRange{6, 8}));
}

TEST(ApplyCommand, AddVolumeAppendsStackedOrIndependent)
{
    scene::Scene s = parse(kTwoTrees);
    scene::Volume top;
    top.parent = 1;
    top.shape = frustum({0, 7, 0}, {0, 9, 0}, 1, 0.2);
    apply(s, scene::AddVolume{.tree = 3, .volume = top});
    ASSERT_EQ(s.trees[0].volumes.size(), 6u);
    EXPECT_EQ(s.trees[0].volumes[5], top);
    scene::Volume side;
    side.kind = scene::VolumeKind::Independent;
    side.parent = 0;
    side.attach = scene::Vec3{0, 3, 0};
    side.shape = frustum({0, 3, 0}, {-2, 5, 0}, 1, 1);
    apply(s, scene::AddVolume{.tree = 9, .volume = side});
    EXPECT_EQ(s.trees[1].volumes.back(), side);
    // A second stacked child of volume 1, and an independent volume without an attach point, are refused.
    expectRejected(s, scene::AddVolume{.tree = 3, .volume = top}, "/c", "already has a stacked child");
    side.attach.reset();
    expectRejected(s, scene::AddVolume{.tree = 9, .volume = side}, "/c", "/trees/1/volumes/2/attach: required");
}

TEST(ApplyCommand, DeleteVolumeTakesItsDependentsAndRenumbers)
{
    scene::Scene s = parse(kTwoTrees);
    const std::vector<scene::Volume> before = s.trees[0].volumes;
    // Volume 1 carries volume 3 (independent on it); 0, 2 and 4 stay, 4 becomes 2.
    apply(s, scene::DeleteVolume{.tree = 3, .volume = 1});
    ASSERT_EQ(s.trees[0].volumes.size(), 3u);
    EXPECT_EQ(s.trees[0].volumes[0], before[0]);
    EXPECT_EQ(s.trees[0].volumes[1], before[2]);
    EXPECT_EQ(s.trees[0].volumes[2], before[4]);
    expectRejected(s, scene::DeleteVolume{.tree = 3, .volume = 0}, "/c/volume", "delete the tree instead");
}

TEST(ApplyCommand, TreeSeedAddAndDelete)
{
    scene::Scene s = parse(kTwoTrees);
    apply(s, scene::SetTreeSeed{.tree = 9, .seed = 1234});
    EXPECT_EQ(s.trees[1].seed, std::optional<uint64_t>(1234));
    scene::Tree t;
    t.id = 20;
    t.position = {-10, 5};
    t.volumes.resize(1);
    t.volumes[0].shape = frustum({0, 0, 0}, {0, 2, 0}, 1, 1);
    apply(s, scene::AddTree{.tree = t});
    EXPECT_EQ(s.trees.back(), t);
    expectRejected(s, scene::AddTree{.tree = t}, "/c/tree/id", "tree id 20 is taken");
    t.id = 21;
    t.position = {100, 0};
    expectRejected(s, scene::AddTree{.tree = t}, "/c", "off the 60 x 60 m terrain");
    scene::ApplyResult r = apply(s, scene::DeleteTree{.tree = 3});
    EXPECT_EQ(r.touched, std::vector<uint32_t>{3});
    ASSERT_EQ(s.trees.size(), 2u);
    EXPECT_EQ(s.trees[0].id, 9u);
    expectRejected(s, scene::DeleteTree{.tree = 3}, "/c/tree", "no tree with id 3");
}

TEST(ApplyCommand, InvalidCommandsLeaveTheDocumentUnchanged)
{
    scene::Scene s = parse(kTwoTrees);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    expectRejected(s, scene::SetVolume{.tree = 3, .volume = 0, .shape = frustum({0, 0, 0}, {0, 4, 0}, nan, 1)}, "/c",
                   "/trees/0/volumes/0/wb: must be in [0, 200], got nan");
    expectRejected(s, scene::SetVolume{.tree = 3, .volume = 0, .shape = frustum({0, 0, 0}, {0, 4, 0}, 300, 1)}, "/c",
                   "/trees/0/volumes/0/wb: must be in [0, 200], got 300");
    scene::GrowthParams p;
    p.firstBuds = {-2, 4};
    expectRejected(s, scene::SetVolumeParams{.tree = 3, .volume = 0, .params = p, .fields = uint32_t(scene::ParamField::FirstBuds)},
                   "/c", "/trees/0/volumes/0/firstBuds/0: must be an integer in [0, 4095], got -2");
    p = {};
    p.gravitropism = {-0.5, 0.5};
    expectRejected(s, scene::SetVolumeParams{.tree = 3, .volume = 0, .params = p, .fields = uint32_t(scene::ParamField::Gravitropism)},
                   "/c/params", "single values");
    expectRejected(s, scene::SetVolumeParams{.tree = 3, .volume = 0, .params = p, .fields = 0}, "/c/params",
                   "names no growth parameter");
    expectRejected(s, scene::MoveVolume{.tree = 3, .volume = 5, .delta = {1, 0, 0}}, "/c/volume",
                   "tree 3 has no volume 5 (it has 5)");
    expectRejected(s, scene::MoveVolume{.tree = 3, .volume = -1, .delta = {1, 0, 0}}, "/c/volume", "no volume -1");
    expectRejected(s, scene::MoveVolume{.tree = 77, .volume = 0, .delta = {1, 0, 0}}, "/c/tree", "no tree with id 77");
    expectRejected(s, scene::MoveVolume{.tree = 3, .volume = 0, .delta = {0, 0, 1000.5}}, "/c", "must be in [-1000, 1000], got 1000.5");
    // Collapsing a volume onto a point.
    expectRejected(s, scene::SetVolume{.tree = 9, .volume = 0, .shape = frustum({0, 1, 0}, {0, 1, 0}, 1, 1)}, "/c",
                   "/trees/1/volumes/0/ct: must differ from cb");
}

// ---- undo and redo ----

TEST(EditHistory, UndoRedoRoundTripsRestoreIdenticalDocuments)
{
    scene::Scene s = smallDefaultForest();
    const uint32_t scattered = s.scatter[0].firstId + 4;
    scene::GrowthParams p;
    p.firstBuds = {3, 5};
    std::vector<scene::Command> commands = {
        scene::SetVolumeParams{.tree = scattered, .volume = 0, .params = p, .fields = uint32_t(scene::ParamField::FirstBuds)},
        scene::MoveVolume{.tree = scattered, .volume = 0, .delta = {0, 0.5, 0}},
        scene::SetTreeSeed{.tree = 1, .seed = 99},                 // an explicit species tree
        scene::DeleteTree{.tree = s.scatter[0].firstId + 7},     // a scattered tree, never edited
        scene::DeleteTree{.tree = scattered},                    // the edited one
    };
    scene::EditHistory h;
    std::vector<scene::Scene> states = {s};
    for (const scene::Command& c : commands) {
        scene::ApplyResult r = h.apply(s, c);
        ASSERT_TRUE(r.ok) << scene::formatError(r.error);
        states.push_back(s);
    }
    EXPECT_NE(states.front(), states.back());
    for (size_t i = commands.size(); i > 0; --i) {
        ASSERT_TRUE(h.undo(s).ok);
        EXPECT_EQ(s, states[i - 1]) << "after undoing command " << i - 1;
    }
    EXPECT_FALSE(h.undo(s).ok);
    EXPECT_EQ(h.undo(s).error.reason, "nothing to undo");
    for (size_t i = 1; i <= commands.size(); ++i) {
        scene::HistoryStep r = h.redo(s);
        ASSERT_TRUE(r.ok);
        EXPECT_EQ(s, states[i]) << "after redoing command " << i - 1;
    }
    EXPECT_FALSE(h.redo(s).ok);
    // A new command after undo drops the redo tail.
    ASSERT_TRUE(h.undo(s).ok);
    ASSERT_TRUE(h.undo(s).ok);
    EXPECT_EQ(h.redoCount(), 2u);
    ASSERT_TRUE(h.apply(s, scene::SetTreeSeed{.tree = 2, .seed = 5}).ok);
    EXPECT_EQ(h.redoCount(), 0u);
    EXPECT_FALSE(h.redo(s).ok);
    // Each step survives save and load.
    for (const scene::Scene& state : states) {
        scene::LoadResult back = scene::parseScene(scene::serializeScene(state), source("scenes/forest.json").string());
        ASSERT_TRUE(back.scene) << scene::formatError(back.errors[0]);
        EXPECT_EQ(*back.scene, state);
    }
}

// ---- making scattered and species trees unique ----

void expectOnlyTreeChanged(const std::string& rel, uint32_t scatterOffset, bool edit)
{
    scene::Scene s = rel == "forest" ? smallDefaultForest() : loadFile(rel);
    const uint32_t id = s.scatter[0].firstId + scatterOffset;
    const std::map<uint32_t, uint64_t> before = grownHashes(s);
    const scene::ExpandResult expandedBefore = scene::expandScene(s);
    const scene::ExpandedTree* old = nullptr;
    for (const scene::ExpandedTree& t : expandedBefore.trees)
        if (t.id == id)
            old = &t;
    ASSERT_TRUE(old);
    if (edit) {
        scene::GrowthParams p;
        p.secondBuds = {1, 2};
        apply(s, scene::SetVolumeParams{.tree = id, .volume = 0, .params = p, .fields = uint32_t(scene::ParamField::SecondBuds)});
    } else {
        // Setting the seed it already grows from: the tree becomes unique and nothing else changes.
        apply(s, scene::SetTreeSeed{.tree = id, .seed = old->spec.seed});
    }
    const scene::Tree& unique = treeById(s, id);
    EXPECT_FALSE(unique.volumes.empty());
    EXPECT_EQ(unique.species, std::optional<std::string>(old->species));
    EXPECT_EQ(s.scatter[0].exclude, std::vector<uint32_t>{id});

    const std::map<uint32_t, uint64_t> after = grownHashes(s);
    ASSERT_EQ(before.size(), after.size());
    for (const auto& [tid, hash] : before) {
        ASSERT_TRUE(after.count(tid)) << tid;
        if (tid == id && edit)
            EXPECT_NE(after.at(tid), hash) << "the edited tree " << tid;
        else
            EXPECT_EQ(after.at(tid), hash) << "tree " << tid;
    }
    scene::ExpandResult e = scene::expandTree(s, id);
    ASSERT_EQ(e.trees.size(), 1u);
    if (!edit)
        expectSameTree(e.trees[0], *old, false);
    // The made-unique Document saves and loads back equal.
    scene::LoadResult back = scene::parseScene(scene::serializeScene(s), source(rel == "forest" ? "scenes/forest.json" : rel).string());
    ASSERT_TRUE(back.scene) << scene::formatError(back.errors[0]);
    EXPECT_EQ(*back.scene, s);
}

TEST(MakeUnique, EditingAScatteredTreeChangesOnlyItsHash) { expectOnlyTreeChanged("forest", 3, true); }

TEST(MakeUnique, AScatteredTreeMadeUniqueGrowsExactlyAsBefore)
{
    for (uint32_t k : {0u, 5u, 11u, 17u})
        expectOnlyTreeChanged("forest", k, false);
}

TEST(MakeUnique, VariantTreesKeepTheirRotationScaleAndTemplate)
{
    // small_forest.json's shrubs have variants: 2.
    for (uint32_t k = 0; k < 7; ++k)
        expectOnlyTreeChanged("tests/export/scenes/small_forest.json", k, false);
    expectOnlyTreeChanged("tests/export/scenes/small_forest.json", 2, true);
}

TEST(MakeUnique, AnExplicitSpeciesTreeGetsItsVolumes)
{
    scene::Scene s = smallDefaultForest();
    const uint64_t before = grownHash(s, 1);
    const scene::ExpandedTree old = scene::expandTree(s, 1).trees.at(0);
    apply(s, scene::SetTreeSeed{.tree = 1, .seed = old.spec.seed});
    EXPECT_FALSE(s.trees[0].volumes.empty());
    EXPECT_EQ(s.trees[0].rotation, std::optional<double>(30));
    EXPECT_EQ(grownHash(s, 1), before);
    expectSameTree(scene::expandTree(s, 1).trees.at(0), old, false);
}

TEST(MakeUnique, DeletingAScatteredTreeExcludesIt)
{
    scene::Scene s = smallDefaultForest();
    const uint32_t id = s.scatter[0].firstId + 2;
    const std::map<uint32_t, uint64_t> before = grownHashes(s);
    apply(s, scene::DeleteTree{.tree = id});
    EXPECT_TRUE(s.trees.size() == 2);
    EXPECT_FALSE(scene::hasTree(s, id));
    std::map<uint32_t, uint64_t> expected = before;
    expected.erase(id);
    EXPECT_EQ(grownHashes(s), expected);
    // The id is free again for a new tree.
    scene::Tree t;
    t.id = id;
    t.position = {0, 0};
    t.species = s.species[0].name;
    apply(s, scene::AddTree{.tree = t});
    EXPECT_TRUE(scene::hasTree(s, id));
}

// ---- expandTree ----

TEST(ExpandTree, EqualsExpandScenesTreeForEveryTree)
{
    for (const char* rel : {"forest", "tests/export/scenes/small_forest.json", "scenes/paper/fig4_independent.json"}) {
        scene::Scene s = std::string(rel) == "forest" ? smallDefaultForest() : loadFile(rel);
        if (std::string(rel) == "forest") {
            // Edited and excluded trees too.
            apply(s, scene::MoveVolume{.tree = s.scatter[0].firstId + 1, .volume = 0, .delta = {0.1, 0, 0}});
            apply(s, scene::DeleteTree{.tree = s.scatter[0].firstId + 2});
        }
        scene::ExpandResult all = scene::expandScene(s);
        ASSERT_TRUE(all.errors.empty());
        for (const scene::ExpandedTree& t : all.trees) {
            scene::ExpandResult one = scene::expandTree(s, t.id);
            ASSERT_EQ(one.trees.size(), 1u) << rel << " tree " << t.id;
            expectSameTree(one.trees[0], t);
        }
        scene::ExpandResult none = scene::expandTree(s, 4000000000u);
        EXPECT_TRUE(none.trees.empty());
        ASSERT_EQ(none.errors.size(), 1u);
        EXPECT_EQ(none.errors[0].reason, "no tree with id 4000000000");
    }
}

// ---- the scene-format addition: "exclude" and "scale" ----

TEST(SceneFormat, ExcludeAndScaleAreStrictAndRoundTrip)
{
    const std::string head = R"({"format": "sylva-scene", "version": 1,
      "species": [{"name": "a", "volumes": [{"height": 3, "bottomWidth": 2, "topWidth": 1}]}],)";
    const std::string scatter = R"("scatter": [{"count": 5, "firstId": 10, "minDistance": 2, "species": {"a": 1}, "exclude": )";
    auto errors = [&](const std::string& body) { return scene::parseScene(head + body, "x.json").errors; };
    auto first = [&](const std::string& body) {
        std::vector<scene::LoadError> e = errors(body);
        return e.empty() ? std::string("no error") : e[0].pointer + ": " + e[0].reason;
    };
    EXPECT_EQ(first(scatter + "[9]}]}"), "/scatter/0/exclude/0: tree id 9 is not one of this scatter's ids 10..14");
    EXPECT_EQ(first(scatter + "[12, 11]}]}"),
              "/scatter/0/exclude/1: ids must be listed in increasing order without repeats, got 11 after 12");
    EXPECT_EQ(first(scatter + "[11, 11]}]}"),
              "/scatter/0/exclude/1: ids must be listed in increasing order without repeats, got 11 after 11");
    EXPECT_EQ(first(scatter + "\"x\"}]}"), "/scatter/0/exclude: expected an array of tree ids, got string");
    EXPECT_EQ(first(scatter + "[-1]}]}"), "/scatter/0/exclude/0: must be an integer in [0, 4294967295], got -1");
    // An explicit tree may take an excluded id, and only an excluded one.
    const std::string tree12 = R"("trees": [{"id": 12, "position": [1, 1], "scale": 1.25, "species": "a"}], )";
    EXPECT_EQ(first(tree12 + scatter + "[12]}]}"), "no error");
    EXPECT_NE(first(tree12 + scatter + "[11]}]}").find("/trees/0/id: tree id 12 is also given to a tree of /scatter/0"),
              std::string::npos);
    EXPECT_EQ(first(R"("trees": [{"id": 1, "position": [1, 1], "scale": 0, "species": "a"}]})"),
              "/trees/0/scale: must be in (0, 100], got 0");

    scene::Scene s = parse(head + tree12 + scatter + "[11, 12, 14]}]}");
    EXPECT_EQ(s.scatter[0].exclude, (std::vector<uint32_t>{11, 12, 14}));
    EXPECT_EQ(s.trees[0].scale, std::optional<double>(1.25));
    EXPECT_EQ(parse(scene::serializeScene(s)), s);
    scene::ExpandResult e = scene::expandScene(s);
    ASSERT_EQ(e.trees.size(), 3u); // 10, 12 (explicit) and 13
    EXPECT_EQ(e.trees[0].id, 10u);
    EXPECT_EQ(e.trees[1].id, 12u);
    EXPECT_EQ(e.trees[1].scale, 1.25f);
    EXPECT_EQ(e.trees[2].id, 13u);
}

// ---- edit scripts ----

TEST(Script, JsonErrorsNameTheFileAndPointer)
{
    const scene::Scene ctx = parse(kTwoTrees);
    auto first = [&](const std::string& commands) {
        std::vector<scene::LoadError> e = scriptErrors(commands, ctx);
        return e.empty() ? std::string("no error") : scene::formatError(e[0]);
    };
    EXPECT_EQ(first(R"([{"op": "moveVolume", "tree": 3, "volume": 0, "delta": [1, 0, 0], "bogus": 1}])"),
              "s.json: /commands/0/bogus: unknown key \"bogus\"");
    EXPECT_EQ(first(R"([{"op": "undo"}, {"op": "moveVolume", "tree": "3", "volume": 0, "delta": [1, 0, 0]}])"),
              "s.json: /commands/1/tree: expected an integer, got string");
    EXPECT_EQ(first(R"([{"op": "resize"}])").substr(0, 45), "s.json: /commands/0/op: unknown command \"resi");
    EXPECT_EQ(first(R"([{"op": "setVolume", "tree": 3, "volume": 1, "cb": [0, 0, 0], "ct": [0, 1, 0], "wb": 300, "wt": 1}])"),
              "s.json: /commands/0/wb: must be in [0, 200], got 300");
    EXPECT_EQ(first(R"([{"op": "setVolume", "tree": 3, "volume": 64, "cb": [0, 0, 0], "ct": [0, 1, 0], "wb": 3, "wt": 1}])"),
              "s.json: /commands/0/volume: must be an integer in [0, 63], got 64");
    EXPECT_EQ(first(R"([{"op": "setVolumeParams", "tree": 3, "volume": 0, "params": {"firstBuds": [4, 2]}}])"),
              "s.json: /commands/0/params/firstBuds: min 4 is above max 2");
    EXPECT_EQ(first(R"([{"op": "setVolumeParams", "tree": 3, "volume": 0, "params": {"branchAngle": {"side": 3}}}])"),
              "s.json: /commands/0/params/branchAngle/side: unknown key \"side\"");
    EXPECT_EQ(first(R"([{"op": "addVolume", "tree": 3, "volume": {"kind": "sideways", "cb": [0, 0, 0], "ct": [0, 1, 0], "wb": 1, "wt": 1}}])"),
              "s.json: /commands/0/volume/kind: expected \"stacked\" or \"independent\", got \"sideways\"");
    EXPECT_EQ(first(R"([{"op": "addTree", "tree": {"id": 50, "position": [0, 0], "species": "oak"}}])"),
              "s.json: /commands/0/tree/species: unknown species \"oak\"");
    EXPECT_EQ(first(R"([{"op": "deleteTree"}])"), "s.json: /commands/0/tree: required");
    EXPECT_EQ(first(R"({"op": "undo"})"), "s.json: /commands: expected an array of commands, got object");
    std::vector<scene::LoadError> e = scene::parseScript(R"({"format": "sylva-scene", "version": 1})", "s.json", ctx).errors;
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(scene::formatError(e[0]), "s.json: /format: expected \"sylva-script\", got \"sylva-scene\"");
    e = scene::parseScript(R"({"format": "sylva-script", "version": 1, "commands": [], "commands": []})", "s.json", ctx).errors;
    ASSERT_FALSE(e.empty());
    EXPECT_NE(e[0].reason.find("duplicate"), std::string::npos);
}

TEST(Script, ApplyErrorsNameTheCommandsPointer)
{
    scene::Scene s = parse(kTwoTrees);
    std::string error;
    scene::Script bad = parseScriptText(R"({"format": "sylva-script", "version": 1, "commands": [
        {"op": "setTreeSeed", "tree": 3, "seed": 4}, {"op": "deleteVolume", "tree": 3, "volume": 9}]})", s);
    EXPECT_FALSE(replay(s, bad, error));
    EXPECT_EQ(error, "s.json: /commands/1/volume: tree 3 has no volume 9 (it has 5)");
    scene::Script redo = parseScriptText(R"({"format": "sylva-script", "version": 1, "commands": [{"op": "redo"}]})", s);
    EXPECT_FALSE(replay(s, redo, error));
    EXPECT_EQ(error, "s.json: /commands/0: nothing to redo");
}

TEST(Script, SerializeThenParseGivesTheSameScript)
{
    const scene::Scene ctx = parse(kTwoTrees);
    const std::string text = R"({"format": "sylva-script", "version": 1, "commands": [
      {"op": "setVolume", "tree": 3, "volume": 1, "cb": [0, 4, 0], "ct": [0.25, 8, 0], "wb": 2.5, "wt": 0.1},
      {"op": "setVolume", "tree": 3, "volume": 0, "lines": {"bottom": [[-1, 0, 0], [1, 0, 0]], "top": [[-1, 3, 0], [1, 3, 0]], "planeNormal": [0, 0, 1]}},
      {"op": "moveVolume", "tree": 3, "volume": 2, "delta": [0.5, 0, -0.5]},
      {"op": "setVolumeParams", "tree": 3, "volume": 0, "params": {"firstBuds": [4, 9], "branchAngle": {"top": 30},
        "gravitropism": -0.3, "forces": {"a1": 2}, "leaves": {"color": [0.1, 0.2, 0.3], "perBranch": 7}}},
      {"op": "addVolume", "tree": 9, "volume": {"kind": "independent", "parent": 0, "attach": [0, 1, 0], "cb": [0, 1, 0], "ct": [1, 2, 0], "wb": 1, "wt": 1, "crownStart": 0.1}},
      {"op": "undo"}, {"op": "redo"},
      {"op": "deleteVolume", "tree": 3, "volume": 4},
      {"op": "setTreeSeed", "tree": 9, "seed": 18446744073709551615},
      {"op": "addTree", "tree": {"id": 40, "position": [5, 5], "rotation": 10, "volumes": [{"cb": [0, 0, 0], "ct": [0, 2, 0], "wb": 1, "wt": 1}]}},
      {"op": "deleteTree", "tree": 40}]})";
    scene::Script script = parseScriptText(text, ctx);
    ASSERT_EQ(script.steps.size(), 11u);
    const auto& params = std::get<scene::SetVolumeParams>(script.steps[3].command);
    EXPECT_EQ(params.fields, scene::ParamField::FirstBuds | scene::ParamField::BranchAngleTop | scene::ParamField::Gravitropism |
                                 scene::ParamField::ForceA1 | scene::ParamField::LeavesColor |
                                 scene::ParamField::LeavesPerBranch);
    EXPECT_EQ(parseScriptText(scene::serializeScript(script), ctx), script);
    scene::Scene s = ctx;
    std::string error;
    EXPECT_TRUE(replay(s, script, error)) << error;
}

// The issue's test: replaying resize a volume, add an independent volume, undo once, redo equals the
// same edits by hand, and the result saves and loads back identical.
TEST(Script, ReplayEqualsTheSameEditsByHand)
{
    const scene::Scene original = loadFile("scenes/paper/fig3_two_line.json");
    scene::ScriptLoadResult loaded = scene::loadScript(source("scenes/scripts/resize_and_branch.json"), original);
    ASSERT_TRUE(loaded.script) << scene::formatError(loaded.errors[0]);
    scene::Scene replayed = original;
    std::string error;
    ASSERT_TRUE(replay(replayed, *loaded.script, error)) << error;

    scene::Scene byHand = original;
    scene::Lines resized = std::get<scene::Lines>(byHand.trees[0].volumes[1].shape);
    resized.top = {{{0.0, 8.6, 0}, {4.4, 9.4, 0}}};
    apply(byHand, scene::SetVolume{.tree = 0, .volume = 1, .shape = resized});
    scene::Volume side;
    side.name = "side branch";
    side.kind = scene::VolumeKind::Independent;
    side.parent = 0;
    side.attach = scene::Vec3{0, 2.6, 0};
    side.shape = frustum({0, 2.6, 0}, {-3.2, 5.2, 0.8}, 1.4, 1.0);
    side.params.firstBuds = {5, 8};
    side.params.gravitropism = {-0.1, -0.1};
    apply(byHand, scene::AddVolume{.tree = 0, .volume = side});

    EXPECT_EQ(replayed, byHand);
    EXPECT_NE(replayed, original);
    ASSERT_EQ(replayed.trees[0].volumes.size(), 3u);
    const uint64_t hash = grownHash(replayed, 0);
    EXPECT_EQ(hash, grownHash(byHand, 0));
    EXPECT_NE(hash, grownHash(original, 0));

    // Save, then load: an identical Document (and the same bytes when saved again).
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("sylva-edit-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::filesystem::path out = dir / "edited.json";
    ASSERT_TRUE(scene::saveScene(replayed, out).ok);
    scene::LoadResult back = scene::loadScene(out);
    ASSERT_TRUE(back.scene) << scene::formatError(back.errors[0]);
    EXPECT_EQ(*back.scene, replayed);
    EXPECT_EQ(grownHash(*back.scene, 0), hash);
    EXPECT_EQ(scene::serializeScene(*back.scene), scene::serializeScene(replayed));
    // A save that fails part-way leaves the previous file as it was.
    const std::string bytes = scene::serializeScene(replayed);
    EXPECT_FALSE(scene::saveScene(original, out, {.failAfterBytes = 10}).ok);
    std::ifstream in(out, std::ios::binary);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), bytes);
    std::filesystem::remove_all(dir);
}

} // namespace
