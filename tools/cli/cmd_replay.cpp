// sylva replay: applies an edit script to a scene headlessly, through the same commands and history
// the window uses (growth/scene/edit_command.h), and reports the trees it touched.
#include "cli/cli_args.h"
#include "bench/bench_stats.h"
#include "cli/command_table.h"
#include "cli/grow_report.h"

#include "growth/scene/command_json.h"
#include "growth/scene/edit_history.h"
#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"
#include "growth/scene/scene_save.h"
#include "growth/tree_hash.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace sylva {

namespace {

const char* kReplayUsage = R"(usage: sylva replay SCENE SCRIPT [-o OUT.json [--in-place]] [--timings] [--json]

Applies the edit commands of SCRIPT (a sylva-script file: scenes/README.md, Edit scripts) to SCENE, in
order, with undo and redo, and prints each tree the commands touched: its id and the 64-bit hash of
the tree as it now grows (the hash `sylva grow --json` prints for it), or that it was deleted.
  -o OUT.json   write the edited scene there (atomically); OUT may be SCENE only with --in-place
  --in-place    allow -o to name SCENE itself
  --timings     after each command, regrow the trees it touched as the window does and report the
                growth and modeling time per edit (expand, grow, mesh, leaves; the paper's Table 1):
                each edit's milliseconds, their median and 95th percentile
  --json        print {"trees": [{"id", "hash", "species", "branches", "leaves", "triangles"} or
                {"id", "deleted": true}], "commands": N, "file": OUT or null}; with --timings also
                "edits": [{"command", "trees", "ms"}] and "edit_ms": {"median", "p95"}
Exit codes: 0 ok, 2 bad input (a bad scene or script, a command that does not apply), 1 a failed write.
)";

using Clock = std::chrono::steady_clock;

struct EditTiming {
    std::string command; // "addVolume", "undo", ...
    size_t trees = 0;    // trees regrown
    double ms = 0;       // expand + grow + mesh + leaves of those trees
};

struct ReplayRequest {
    std::string scenePath, scriptPath;
    std::optional<std::string> outPath;
    bool timings = false, json = false;
};

// What replaying did: the trees it touched, each as it now grows, and per-edit timings.
struct Replayed {
    size_t commands = 0;
    std::set<uint32_t> touched;
    std::vector<EditTiming> edits;
    nlohmann::ordered_json trees = nlohmann::ordered_json::array();
};

bool sameFile(const std::string& a, const std::string& b)
{
    std::error_code ec;
    if (std::filesystem::equivalent(a, b, ec))
        return true;
    return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

// Parses the options: nothing to go on, else the exit code.
std::optional<int> parseRequest(int argc, char** argv, ReplayRequest& r)
{
    CliArgs args(argc, argv, {"o"}, {"json", "in-place", "timings", "help"});
    if (args.flag("help"))
        return printHelp(kReplayUsage);
    if (!args.ok() || args.positional().size() != 2)
        return usageError("replay", args.ok() ? "expected SCENE and SCRIPT" : args.error(), kReplayUsage);
    r.scenePath = args.positional()[0];
    r.scriptPath = args.positional()[1];
    r.outPath = args.value("o");
    r.timings = args.flag("timings");
    r.json = args.flag("json");
    if (args.flag("in-place") && !r.outPath) {
        std::fprintf(stderr, "sylva replay: --in-place needs -o SCENE\n");
        return 2;
    }
    if (r.outPath && sameFile(*r.outPath, r.scenePath) && !args.flag("in-place")) {
        std::fprintf(stderr, "sylva replay: -o %s would overwrite the input scene; add --in-place to allow it\n",
                     r.outPath->c_str());
        return 2;
    }
    if (std::string problem = r.outPath ? scene::destinationProblem(*r.outPath) : ""; !problem.empty()) {
        std::fprintf(stderr, "sylva replay: %s\n", problem.c_str());
        return 2;
    }
    return std::nullopt;
}

// Expands and grows tree `id` into `result`; prints the errors and returns false when it cannot.
struct TreeGrowing {
    growth::TreeBuilder builder;
    growth::TreeResult result;
};

bool growTree(const scene::Scene& doc, uint32_t id, const ReplayRequest& r, TreeGrowing& g,
              std::string* species = nullptr)
{
    scene::ExpandResult e = scene::expandTree(doc, id, r.scenePath);
    for (const scene::LoadError& err : e.errors)
        std::fprintf(stderr, "%s\n", scene::formatError(err).c_str());
    if (!e.errors.empty())
        return false;
    g.builder.build(e.trees[0].spec, g.result);
    if (species)
        *species = e.trees[0].species;
    return true;
}

// One script step through the history; the trees it touched, or nothing after printing the error.
std::optional<std::vector<uint32_t>> applyStep(scene::Scene& doc, scene::EditHistory& history,
                                               const scene::ScriptStep& step, const ReplayRequest& r)
{
    const scene::ApplyOptions where{.file = r.scriptPath, .pointer = step.pointer};
    bool ok = false;
    scene::LoadError error;
    std::vector<uint32_t> ids;
    bool wholeScene = false;
    // A scene-wide step (a species, the terrain, a brush stroke) touched the trees whose expansion changed.
    const scene::Scene before = step.kind == scene::ScriptStep::Kind::Apply && !scene::commandTree(step.command)
                                    ? doc
                                    : scene::Scene{};
    if (step.kind == scene::ScriptStep::Kind::Apply) {
        scene::ApplyResult a = history.apply(doc, step.command, where);
        ok = a.ok, error = a.error, ids = a.touched, wholeScene = a.wholeScene;
        if (ok && !a.note.empty()) // what the command could not keep (deriveSpecies: independent volumes)
            std::fprintf(stderr, "%s: %s: note: %s\n", r.scriptPath.c_str(), step.pointer.c_str(), a.note.c_str());
    } else {
        const scene::Scene old = doc;
        scene::HistoryStep h =
            step.kind == scene::ScriptStep::Kind::Undo ? history.undo(doc, where) : history.redo(doc, where);
        ok = h.ok, error = h.error, ids = h.touched, wholeScene = h.wholeScene;
        if (ok && wholeScene)
            return scene::changedTrees(scene::expandScene(old).trees, scene::expandScene(doc).trees);
    }
    if (!ok) {
        std::fprintf(stderr, "%s\n", scene::formatError(error).c_str());
        return std::nullopt;
    }
    if (wholeScene)
        return scene::changedTrees(scene::expandScene(before).trees, scene::expandScene(doc).trees);
    return ids;
}

// Applies every step; with --timings regrows each step's trees and times it (the paper's Table 1).
bool replaySteps(scene::Scene& doc, const scene::Script& script, const ReplayRequest& r, Replayed& out)
{
    scene::EditHistory history;
    TreeGrowing growing;
    out.commands = script.steps.size();
    for (const scene::ScriptStep& step : script.steps) {
        std::optional<std::vector<uint32_t>> ids = applyStep(doc, history, step, r);
        if (!ids)
            return false;
        out.touched.insert(ids->begin(), ids->end());
        if (!r.timings)
            continue;
        EditTiming timing;
        timing.command = step.kind == scene::ScriptStep::Kind::Apply ? scene::commandName(step.command)
                         : step.kind == scene::ScriptStep::Kind::Undo ? "undo"
                                                                       : "redo";
        const Clock::time_point t0 = Clock::now();
        for (uint32_t id : *ids) {
            if (!scene::hasTree(doc, id))
                continue;
            if (!growTree(doc, id, r, growing))
                return false;
            ++timing.trees;
        }
        timing.ms = 1000.0 * std::chrono::duration<double>(Clock::now() - t0).count();
        out.edits.push_back(std::move(timing));
    }
    return true;
}

// Each touched tree as it now grows (its hash is what `sylva grow --json` prints), or deleted.
bool describeTrees(const scene::Scene& doc, const ReplayRequest& r, Replayed& out)
{
    TreeGrowing growing;
    for (uint32_t id : out.touched) {
        nlohmann::ordered_json t;
        t["id"] = id;
        if (!scene::hasTree(doc, id)) {
            t["deleted"] = true;
            out.trees.push_back(std::move(t));
            continue;
        }
        std::string species;
        if (!growTree(doc, id, r, growing, &species))
            return false;
        growth::TreeStats stats = growth::statsOf(growing.result);
        t["hash"] = hexHash(growth::hashTree(growing.result));
        t["species"] = species;
        t["branches"] = stats.branches;
        t["leaves"] = stats.leaves;
        t["triangles"] = stats.triangles;
        out.trees.push_back(std::move(t));
    }
    return true;
}

void printJson(const ReplayRequest& r, Replayed& out, const std::vector<double>& editMs)
{
    nlohmann::ordered_json json;
    json["trees"] = std::move(out.trees);
    json["commands"] = out.commands;
    json["file"] = r.outPath ? nlohmann::ordered_json(*r.outPath) : nlohmann::ordered_json(nullptr);
    if (r.timings) {
        nlohmann::ordered_json list = nlohmann::ordered_json::array();
        for (const EditTiming& t : out.edits)
            list.push_back({{"command", t.command}, {"trees", t.trees}, {"ms", t.ms}});
        json["edits"] = std::move(list);
        json["edit_ms"] = {{"median", percentile(editMs, 0.5)}, {"p95", percentile(editMs, 0.95)}};
    }
    std::printf("%s\n", json.dump(2).c_str());
}

void printText(const ReplayRequest& r, const Replayed& out, const std::vector<double>& editMs)
{
    std::printf("replayed %zu commands of %s on %s%s%s\n", out.commands, r.scriptPath.c_str(), r.scenePath.c_str(),
                r.outPath ? ", wrote " : "", r.outPath ? r.outPath->c_str() : "");
    for (const nlohmann::ordered_json& t : out.trees) {
        if (t.contains("deleted"))
            std::printf("  tree %u: deleted\n", t["id"].get<uint32_t>());
        else
            std::printf("  tree %u: hash %s, %zu branches, %zu triangles\n", t["id"].get<uint32_t>(),
                        t["hash"].get<std::string>().c_str(), t["branches"].get<size_t>(), t["triangles"].get<size_t>());
    }
    if (!r.timings)
        return;
    std::printf("growth and modeling per edit (expand, grow, mesh, leaves):\n");
    for (size_t i = 0; i < out.edits.size(); ++i)
        std::printf("  %zu %-16s %8.2f ms\n", i + 1, out.edits[i].command.c_str(), out.edits[i].ms);
    std::printf("  median %.2f ms, p95 %.2f ms over %zu edits\n", percentile(editMs, 0.5), percentile(editMs, 0.95),
                out.edits.size());
}

} // namespace

int runReplay(int argc, char** argv)
{
    ReplayRequest r;
    if (std::optional<int> rc = parseRequest(argc, argv, r))
        return *rc;
    scene::LoadResult loaded = scene::loadScene(r.scenePath);
    for (const scene::LoadError& e : loaded.errors)
        std::fprintf(stderr, "%s\n", scene::formatError(e).c_str());
    if (!loaded.scene)
        return 2;
    scene::Scene doc = std::move(*loaded.scene);
    scene::ScriptLoadResult script = scene::loadScript(r.scriptPath, doc);
    for (const scene::LoadError& e : script.errors)
        std::fprintf(stderr, "%s\n", scene::formatError(e).c_str());
    if (!script.script)
        return 2;
    Replayed out;
    if (!replaySteps(doc, *script.script, r, out))
        return 2;
    if (r.outPath) {
        // Presets were read relative to the scene's folder: saved elsewhere, their paths are rewritten.
        scene::WriteResult w =
            scene::saveScene(doc, *r.outPath, {.presetFolder = std::filesystem::path(r.scenePath).parent_path()});
        if (!w.ok) {
            std::fprintf(stderr, "sylva replay: cannot write %s: %s\n", r.outPath->c_str(), w.error.c_str());
            return 1;
        }
    }
    if (!describeTrees(doc, r, out))
        return 2;
    std::vector<double> editMs;
    for (const EditTiming& t : out.edits)
        editMs.push_back(t.ms);
    r.json ? printJson(r, out, editMs) : printText(r, out, editMs);
    return 0;
}

} // namespace sylva
