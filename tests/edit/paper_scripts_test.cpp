// The paper's Fig. 3 and Fig. 4 as the edits a user makes (scenes/scripts/fig*_edits.json): replayed on
// an empty scene, they give the hand-written paper scenes' Documents and tree hashes.
#include "growth/scene/command_json.h"
#include "growth/scene/edit_history.h"
#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"
#include "growth/tree_hash.h"

#include "edit_test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

namespace {

using sylva::edit_testing::grownHashes;
using sylva::edit_testing::loadFile;
using sylva::edit_testing::source;

// Replays `script` on `empty` as `sylva replay` does; returns the edited Document.
scene::Scene replayed(const std::string& empty, const std::string& script)
{
    scene::Scene doc = loadFile(empty);
    scene::ScriptLoadResult loaded = scene::loadScript(source(script), doc);
    EXPECT_TRUE(loaded.script) << (loaded.errors.empty() ? "" : scene::formatError(loaded.errors[0]));
    if (!loaded.script)
        return doc;
    scene::EditHistory history;
    for (const scene::ScriptStep& step : loaded.script->steps) {
        const scene::ApplyOptions where{.file = script, .pointer = step.pointer};
        if (step.kind == scene::ScriptStep::Kind::Apply) {
            scene::ApplyResult r = history.apply(doc, step.command, where);
            EXPECT_TRUE(r.ok) << scene::formatError(r.error);
        } else {
            scene::HistoryStep r = step.kind == scene::ScriptStep::Kind::Undo ? history.undo(doc, where)
                                                                              : history.redo(doc, where);
            EXPECT_TRUE(r.ok) << scene::formatError(r.error);
        }
    }
    return doc;
}

void expectScriptGivesScene(const std::string& empty, const std::string& script, const std::string& paper)
{
    const scene::Scene start = loadFile(empty);
    EXPECT_TRUE(start.trees.empty());
    const scene::Scene paperScene = loadFile(paper);
    const scene::Scene edited = replayed(empty, script);
    EXPECT_EQ(edited, paperScene);
    const std::map<uint32_t, uint64_t> hashes = grownHashes(edited);
    ASSERT_EQ(hashes.size(), 1u);
    EXPECT_EQ(hashes, grownHashes(paperScene));
}

TEST(PaperScripts, Fig3EditsFromAnEmptySceneGiveTheFig3Scene)
{
    expectScriptGivesScene("scenes/scripts/fig3_empty.json", "scenes/scripts/fig3_edits.json",
                           "scenes/paper/fig3_two_line.json");
}

TEST(PaperScripts, Fig4EditsFromAnEmptySceneGiveTheFig4Scene)
{
    expectScriptGivesScene("scenes/scripts/fig4_empty.json", "scenes/scripts/fig4_edits.json",
                           "scenes/paper/fig4_independent.json");
}

TEST(PaperScripts, EveryStepOfTheFig3ScriptIsAnEditOfTheSameTree)
{
    scene::Scene doc = loadFile("scenes/scripts/fig3_empty.json");
    scene::ScriptLoadResult loaded = scene::loadScript(source("scenes/scripts/fig3_edits.json"), doc);
    ASSERT_TRUE(loaded.script);
    ASSERT_GE(loaded.script->steps.size(), 3u);
    EXPECT_EQ(scene::commandName(loaded.script->steps[0].command), std::string("addTree"));
    for (const scene::ScriptStep& step : loaded.script->steps) {
        ASSERT_EQ(step.kind, scene::ScriptStep::Kind::Apply);
        EXPECT_EQ(scene::commandTree(step.command), 0u);
    }
}

} // namespace
