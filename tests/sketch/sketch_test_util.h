// Helpers for the sketch tests: the shipped sketch scripts replayed on their canvas, and a tree's
// branches as `sylva inspect` reports them.
#pragma once

#include "growth/scene/command_json.h"
#include "growth/scene/edit_history.h"
#include "growth/scene/scene_load.h"
#include "growth/sketch/branch_info.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

namespace sylva::sketch_testing {

inline std::filesystem::path source(const std::string& rel) { return std::filesystem::path(SYLVA_SOURCE_DIR) / rel; }

inline scene::Scene canvas()
{
    scene::LoadResult r = scene::loadScene(source("scenes/scripts/sketch/canvas.json"));
    EXPECT_TRUE(r.scene) << (r.errors.empty() ? "" : scene::formatError(r.errors[0]));
    return r.scene ? *r.scene : scene::Scene{};
}

// Applies every step of the script (relative to the source root) to `doc`; each must succeed.
inline void replay(scene::Scene& doc, const std::string& script, scene::EditHistory& history)
{
    scene::ScriptLoadResult loaded = scene::loadScript(source(script), doc);
    ASSERT_TRUE(loaded.script) << (loaded.errors.empty() ? "" : scene::formatError(loaded.errors[0]));
    for (const scene::ScriptStep& step : loaded.script->steps) {
        const scene::ApplyOptions where{.file = script, .pointer = step.pointer};
        if (step.kind == scene::ScriptStep::Kind::Apply) {
            scene::ApplyResult r = history.apply(doc, step.command, where);
            ASSERT_TRUE(r.ok) << scene::formatError(r.error);
        } else {
            scene::HistoryStep r = step.kind == scene::ScriptStep::Kind::Undo ? history.undo(doc, where) : history.redo(doc, where);
            ASSERT_TRUE(r.ok) << scene::formatError(r.error);
        }
    }
}

inline scene::Scene replayed(const std::string& script)
{
    scene::Scene doc = canvas();
    scene::EditHistory history;
    replay(doc, script, history);
    return doc;
}

inline const sketch::SketchTree& sketchOf(const scene::Scene& doc)
{
    static const sketch::SketchTree empty;
    for (const scene::Tree& t : doc.trees)
        if (t.sketch)
            return *t.sketch;
    ADD_FAILURE() << "no sketched tree";
    return empty;
}

// The branches by id.
inline std::map<uint32_t, sketch::BranchInfo> branches(const scene::Scene& doc)
{
    std::map<uint32_t, sketch::BranchInfo> out;
    for (const sketch::BranchInfo& b : sketch::describeSketch(sketchOf(doc)))
        out[b.id] = b;
    return out;
}

} // namespace sylva::sketch_testing
