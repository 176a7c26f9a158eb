// The window's recovery file (growth/scene/recovery_file.h) and the model of unsaved edits it is written
// from (growth/scene/unsaved_edits.h): the file reads back equal and is read strictly; the script the
// model gives rebuilds, from the base document, the document and the undo / redo stacks of the history
// it followed.
#include "scene_test_util.h"

#include "growth/scene/atomic_file.h"
#include "growth/scene/edit_history.h"
#include "growth/scene/recovery_file.h"
#include "growth/scene/unsaved_edits.h"

#include <gtest/gtest.h>

namespace {

using scene::ScriptStep;

scene::Scene sampleScene() { return scene_test::oneTreeScene(3); }

ScriptStep seed(uint64_t value) { return {ScriptStep::Kind::Apply, scene::SetTreeSeed{1, value}, {}}; }
ScriptStep undo() { return {ScriptStep::Kind::Undo, {}, {}}; }
ScriptStep redo() { return {ScriptStep::Kind::Redo, {}, {}}; }

scene::RecoveryFile sampleRecovery()
{
    scene::RecoveryFile r;
    r.scene = "/home/someone/scenes/my \"forest\".json";
    r.sceneBytes = 1234;
    r.sceneHash = 0x0123456789abcdefull;
    r.written = "2026-12-16 22:43:29 UTC";
    r.edits = 1;
    r.script.steps = {seed(7), seed(8), undo()};
    for (size_t i = 0; i < r.script.steps.size(); ++i)
        r.script.steps[i].pointer = "/commands/" + std::to_string(i);
    return r;
}

// The first error of parsing `text` as "POINTER: reason".
std::string firstError(const std::string& text)
{
    scene::RecoveryLoadResult r = scene::parseRecovery(text, "r.json", sampleScene());
    return r.errors.empty() ? "" : r.errors[0].pointer + ": " + r.errors[0].reason;
}

// Applies `steps` to `document` through `history`, as the window and sylva replay do.
void play(scene::Scene& document, scene::EditHistory& history, const std::vector<ScriptStep>& steps)
{
    for (const ScriptStep& s : steps) {
        bool ok = s.kind == ScriptStep::Kind::Apply  ? history.apply(document, s.command).ok
                  : s.kind == ScriptStep::Kind::Undo ? history.undo(document).ok
                                                     : history.redo(document).ok;
        ASSERT_TRUE(ok);
    }
}

TEST(RecoveryFile, ReadsBackEqual)
{
    const scene::RecoveryFile r = sampleRecovery();
    const std::string text = scene::serializeRecovery(r);
    scene::RecoveryLoadResult back = scene::parseRecovery(text, "r.json", sampleScene());
    ASSERT_TRUE(back.errors.empty()) << scene::formatError(back.errors[0]);
    EXPECT_EQ(*back.recovery, r);
    EXPECT_NE(text.find("\"sceneHash\": \"0123456789abcdef\""), std::string::npos) << text;
}

TEST(RecoveryFile, LoadsFromDisk)
{
    scene_test::TempDir tmp;
    const auto path = tmp.path() / "r.recovery.json";
    ASSERT_TRUE(scene::writeFileAtomic(path, scene::serializeRecovery(sampleRecovery())).ok);
    scene::RecoveryLoadResult back = scene::loadRecovery(path, sampleScene());
    ASSERT_TRUE(back.recovery);
    EXPECT_EQ(*back.recovery, sampleRecovery());
    scene::RecoveryLoadResult missing = scene::loadRecovery(tmp.path() / "none.json", sampleScene());
    ASSERT_EQ(missing.errors.size(), 1u);
    EXPECT_NE(missing.errors[0].reason.find("cannot open"), std::string::npos);
}

TEST(RecoveryFile, IsReadStrictly)
{
    const std::string good = scene::serializeRecovery(sampleRecovery());
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string t = good;
        t.replace(t.find(from), from.size(), to);
        return t;
    };
    EXPECT_EQ(firstError(replaced("sylva-recovery", "sylva-scene")),
              "/format: expected \"sylva-recovery\", got \"sylva-scene\"");
    EXPECT_EQ(firstError(replaced("\"version\": 1", "\"version\": 2")),
              "/version: unsupported version 2 (this Sylva reads 1)");
    EXPECT_EQ(firstError(replaced("0123456789abcdef", "0123")),
              "/sceneHash: expected 16 lower-case hex digits, got \"0123\"");
    EXPECT_EQ(firstError(replaced("\"edits\": 1", "\"edits\": -1")),
              "/edits: must be a non-negative integer, got -1");
    EXPECT_EQ(firstError(replaced("\"edits\"", "\"extra\": 0, \"edits\"")), "/extra: unknown key \"extra\"");
    EXPECT_EQ(firstError(replaced("\"setTreeSeed\"", "\"growTaller\"")).substr(0, 20), "/script/commands/0/o");
    EXPECT_EQ(firstError(replaced(" \"written\"", " \"when\"")), "/when: unknown key \"when\"");
    EXPECT_EQ(firstError(good.substr(0, good.find("\"script\""))).empty(), false); // cut short: a syntax error
    EXPECT_EQ(firstError("[]"), ": expected an object, got array");
}

TEST(RecoveryFile, ContentHashIsFnv1a)
{
    EXPECT_EQ(scene::contentHash(""), 0xcbf29ce484222325ull);
    EXPECT_EQ(scene::contentHash("a"), 0xaf63dc4c8601ec8cull);
}

TEST(UnsavedEdits, ScriptRebuildsTheHistory)
{
    const std::vector<ScriptStep> steps = {seed(1), seed(2), seed(3), undo(), undo(), redo(), seed(4), seed(5), undo()};
    scene::Scene document = sampleScene();
    scene::EditHistory history;
    play(document, history, steps);
    scene::UnsavedEdits edits;
    for (const ScriptStep& s : steps)
        edits.record(s);
    ASSERT_TRUE(edits.script());
    // In effect: 1, 2, 4; 5 can be redone.
    EXPECT_EQ(edits.editsAboveBase(), 3u);
    scene::Scene replayed = sampleScene();
    scene::EditHistory rebuilt;
    play(replayed, rebuilt, edits.script()->steps);
    EXPECT_TRUE(replayed == document);
    EXPECT_EQ(rebuilt.undoCount(), history.undoCount());
    EXPECT_EQ(rebuilt.redoCount(), history.redoCount());
    // Redo, then undo everything: the same documents on the way.
    play(document, history, {redo(), undo(), undo(), undo(), undo()});
    play(replayed, rebuilt, {redo(), undo(), undo(), undo(), undo()});
    EXPECT_TRUE(replayed == document);
    EXPECT_TRUE(replayed == sampleScene());
    EXPECT_TRUE(edits.unsaved());
}

TEST(UnsavedEdits, ASaveOfTheSceneIsTheNewBase)
{
    scene::Scene document = sampleScene();
    scene::EditHistory history;
    scene::UnsavedEdits edits;
    auto step = [&](const ScriptStep& s) {
        play(document, history, {s});
        edits.record(s);
    };
    step(seed(1));
    step(seed(2));
    const scene::Scene saved = document; // the scene file now
    edits.baseSaved();
    EXPECT_FALSE(edits.unsaved());
    EXPECT_EQ(edits.editsAboveBase(), 0u);
    step(seed(3));
    ASSERT_TRUE(edits.script());
    const std::vector<ScriptStep> after = {{ScriptStep::Kind::Apply, scene::SetTreeSeed{1, 3}, "/commands/0"}};
    EXPECT_EQ(edits.script()->steps, after);
    scene::Scene replayed = saved;
    scene::EditHistory rebuilt;
    play(replayed, rebuilt, edits.script()->steps);
    EXPECT_TRUE(replayed == document);
    // Undone past the save: no longer edits on the saved file; redo brings it back.
    step(undo());
    step(undo());
    EXPECT_FALSE(edits.script());
    EXPECT_TRUE(edits.unsaved());
    step(redo());
    ASSERT_TRUE(edits.script());
    EXPECT_FALSE(edits.unsaved());
    // A new edit below the save leaves the saved file behind until the next save.
    step(undo());
    step(seed(9));
    EXPECT_FALSE(edits.script());
    EXPECT_EQ(edits.editsAboveBase(), 0u);
    edits.baseSaved();
    step(seed(10));
    EXPECT_EQ(edits.editsAboveBase(), 1u);
}

TEST(UnsavedEdits, ASaveElsewhereKeepsTheBase)
{
    scene::UnsavedEdits edits;
    edits.record(seed(1));
    edits.record(seed(2));
    edits.savedElsewhere();
    EXPECT_FALSE(edits.unsaved());
    ASSERT_TRUE(edits.script());
    EXPECT_EQ(edits.script()->steps.size(), 2u);
    edits.record(undo());
    EXPECT_TRUE(edits.unsaved());
    edits.record(redo());
    EXPECT_FALSE(edits.unsaved());
}

} // namespace
