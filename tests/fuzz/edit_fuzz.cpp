// Fuzz target: edit commands APPLIED to a small shipped scene, with undo and redo. The first byte picks
// the scene (kScenes); the rest is the inside of a script's "commands" array (one or more command
// objects, comma-separated, "undo" and "redo" steps included). Checked after every step:
//   - a command applied saves and loads back equal (edit_command.h: the loader's own rules);
//   - a refused command, an undo or a redo with nothing to do leaves the Document unchanged;
//   - an undo gives back the Document before the command, a redo the one after it.
#include "fuzz_support.h"

#include "growth/scene/command_json.h"
#include "growth/scene/edit_history.h"
#include "growth/scene/scene_save.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <vector>

namespace {

// Scenes the shipped scripts start from, and scenes with scatters, understory, sketches and an edited terrain.
constexpr const char* kScenes[] = {
    "scenes/scripts/fig3_empty.json",     "scenes/scripts/fig4_empty.json", "scenes/scripts/ecosystem_empty.json",
    "scenes/scripts/sketch/canvas.json",  "scenes/paper/fig3_two_line.json", "tests/scenes/render_understory.json",
    "tests/scenes/sketch_both.json",      "tests/scenes/terrain_edited.json",
};
constexpr size_t kSceneCount = std::size(kScenes);
constexpr size_t kMaxSteps = 64; // keeps one input's work bounded

struct Start {
    std::string file;
    scene::Scene doc;
};

const std::vector<Start>& starts()
{
    static const std::vector<Start> all = [] {
        std::vector<Start> v;
        for (const char* s : kScenes) {
            std::filesystem::path p = fuzz::sourceDir() / s;
            v.push_back({p.string(), fuzz::loadShipped(p)});
        }
        return v;
    }();
    return all;
}

std::string describe(const scene::ScriptStep& step)
{
    return step.pointer + ": " + (step.kind == scene::ScriptStep::Kind::Apply ? scene::commandName(step.command)
                                  : step.kind == scene::ScriptStep::Kind::Undo ? "undo"
                                                                              : "redo");
}

// With SYLVA_FUZZ_VERBOSE set (reproducing a finding), each step's outcome goes to stderr.
void report(const std::string& what, bool ok, const std::string& why = {})
{
    static const bool verbose = std::getenv("SYLVA_FUZZ_VERBOSE") != nullptr;
    if (verbose)
        std::fprintf(stderr, "%s: %s%s%s\n", what.c_str(), ok ? "applied" : "refused", why.empty() ? "" : ": ", why.c_str());
}

// Replays the steps through an EditHistory, keeping the Documents it must give back on undo and redo.
void replay(const Start& start, const scene::Script& script)
{
    scene::Scene doc = start.doc;
    scene::EditHistory history;
    std::vector<scene::Scene> done{doc}; // done.back() is the current Document
    std::vector<scene::Scene> undone;
    for (const scene::ScriptStep& step : script.steps) {
        const std::string what = describe(step);
        if (step.kind == scene::ScriptStep::Kind::Apply) {
            scene::ApplyResult r = history.apply(doc, step.command, {.file = "fuzz", .pointer = step.pointer});
            report(what, r.ok, r.ok ? "" : r.error.reason);
            if (r.ok) {
                fuzz::checkSavesBack(doc, start.file, what.c_str());
                done.push_back(doc);
                undone.clear();
            }
        } else if (step.kind == scene::ScriptStep::Kind::Undo) {
            bool ok = history.undo(doc).ok;
            report(what, ok);
            if (ok) {
                undone.push_back(std::move(done.back()));
                done.pop_back();
            }
        } else {
            bool ok = history.redo(doc).ok;
            report(what, ok);
            if (ok) {
                done.push_back(std::move(undone.back()));
                undone.pop_back();
            }
        }
        if (!(doc == done.back()))
            fuzz::fail("the Document is not what " + what + " should leave", scene::serializeScene(doc));
    }
    while (history.undo(doc).ok)
        done.pop_back();
    if (!(doc == start.doc) || done.size() != 1)
        fuzz::fail("undoing every command does not give the scene back", scene::serializeScene(doc));
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    if (size == 0)
        return -1;
    const Start& start = starts()[data[0] % kSceneCount];
    const std::filesystem::path folder = std::filesystem::path(start.file).parent_path();
    const std::string_view commands(reinterpret_cast<const char*>(data + 1), size - 1);
    std::string text = R"({"format": "sylva-script", "version": 1, "commands": [)";
    text.append(commands);
    text += "]}";
    if (!fuzz::presetsStayInScenes(text, folder))
        return -1;
    scene::ScriptLoadResult r = scene::parseScript(text, (folder / "fuzz_script.json").string(), start.doc);
    fuzz::checkErrors(r.errors);
    for (const scene::LoadError& e : r.errors)
        report(e.pointer, false, e.reason);
    if (!r.script || r.script->steps.size() > kMaxSteps)
        return 0;
    replay(start, *r.script);
    return 0;
}
