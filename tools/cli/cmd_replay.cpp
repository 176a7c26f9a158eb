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

bool sameFile(const std::string& a, const std::string& b)
{
    std::error_code ec;
    if (std::filesystem::equivalent(a, b, ec))
        return true;
    return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

} // namespace

int runReplay(int argc, char** argv)
{
    CliArgs args(argc, argv, {"o"}, {"json", "in-place", "timings", "help"});
    if (args.flag("help")) {
        std::fputs(kReplayUsage, stdout);
        return 0;
    }
    if (!args.ok() || args.positional().size() != 2) {
        std::fprintf(stderr, "sylva replay: %s\n\n%s", args.ok() ? "expected SCENE and SCRIPT" : args.error().c_str(),
                     kReplayUsage);
        return 2;
    }
    const std::string scenePath = args.positional()[0];
    const std::string scriptPath = args.positional()[1];
    std::optional<std::string> outPath = args.value("o");
    if (args.flag("in-place") && !outPath) {
        std::fprintf(stderr, "sylva replay: --in-place needs -o SCENE\n");
        return 2;
    }
    if (outPath && sameFile(*outPath, scenePath) && !args.flag("in-place")) {
        std::fprintf(stderr, "sylva replay: -o %s would overwrite the input scene; add --in-place to allow it\n",
                     outPath->c_str());
        return 2;
    }

    scene::LoadResult loaded = scene::loadScene(scenePath);
    if (!loaded.scene) {
        for (const scene::LoadError& e : loaded.errors)
            std::fprintf(stderr, "%s\n", scene::formatError(e).c_str());
        return 2;
    }
    scene::Scene doc = std::move(*loaded.scene);
    scene::ScriptLoadResult script = scene::loadScript(scriptPath, doc);
    if (!script.script) {
        for (const scene::LoadError& e : script.errors)
            std::fprintf(stderr, "%s\n", scene::formatError(e).c_str());
        return 2;
    }

    const bool timings = args.flag("timings");
    std::vector<EditTiming> edits;
    growth::TreeBuilder builder;
    growth::TreeResult result;

    scene::EditHistory history;
    std::set<uint32_t> touched;
    for (const scene::ScriptStep& step : script.script->steps) {
        const scene::ApplyOptions where{.file = scriptPath, .pointer = step.pointer};
        bool ok = false;
        scene::LoadError error;
        std::vector<uint32_t> ids;
        if (step.kind == scene::ScriptStep::Kind::Apply) {
            scene::ApplyResult r = history.apply(doc, step.command, where);
            ok = r.ok;
            error = r.error;
            ids = r.touched;
        } else {
            scene::HistoryStep r = step.kind == scene::ScriptStep::Kind::Undo ? history.undo(doc, where)
                                                                              : history.redo(doc, where);
            ok = r.ok;
            error = r.error;
            ids = r.touched;
        }
        if (!ok) {
            std::fprintf(stderr, "%s\n", scene::formatError(error).c_str());
            return 2;
        }
        touched.insert(ids.begin(), ids.end());
        if (!timings)
            continue;
        EditTiming timing;
        timing.command = step.kind == scene::ScriptStep::Kind::Apply ? scene::commandName(step.command)
                         : step.kind == scene::ScriptStep::Kind::Undo ? "undo"
                                                                       : "redo";
        const Clock::time_point t0 = Clock::now();
        for (uint32_t id : ids) {
            if (!scene::hasTree(doc, id))
                continue;
            scene::ExpandResult e = scene::expandTree(doc, id, scenePath);
            if (!e.errors.empty()) {
                for (const scene::LoadError& err : e.errors)
                    std::fprintf(stderr, "%s\n", scene::formatError(err).c_str());
                return 2;
            }
            builder.build(e.trees[0].spec, result);
            ++timing.trees;
        }
        timing.ms = 1000.0 * std::chrono::duration<double>(Clock::now() - t0).count();
        edits.push_back(std::move(timing));
    }
    std::vector<double> editMs;
    for (const EditTiming& t : edits)
        editMs.push_back(t.ms);

    if (outPath) {
        scene::WriteResult w = scene::saveScene(doc, *outPath);
        if (!w.ok) {
            std::fprintf(stderr, "sylva replay: cannot write %s: %s\n", outPath->c_str(), w.error.c_str());
            return 1;
        }
    }

    nlohmann::ordered_json trees = nlohmann::ordered_json::array();
    for (uint32_t id : touched) {
        nlohmann::ordered_json t;
        t["id"] = id;
        if (!scene::hasTree(doc, id)) {
            t["deleted"] = true;
            trees.push_back(std::move(t));
            continue;
        }
        scene::ExpandResult e = scene::expandTree(doc, id, scenePath);
        if (!e.errors.empty()) {
            for (const scene::LoadError& err : e.errors)
                std::fprintf(stderr, "%s\n", scene::formatError(err).c_str());
            return 2;
        }
        builder.build(e.trees[0].spec, result);
        growth::TreeStats stats = growth::statsOf(result);
        t["hash"] = hexHash(growth::hashTree(result));
        t["species"] = e.trees[0].species;
        t["branches"] = stats.branches;
        t["leaves"] = stats.leaves;
        t["triangles"] = stats.triangles;
        trees.push_back(std::move(t));
    }

    if (args.flag("json")) {
        nlohmann::ordered_json out;
        out["trees"] = std::move(trees);
        out["commands"] = script.script->steps.size();
        out["file"] = outPath ? nlohmann::ordered_json(*outPath) : nlohmann::ordered_json(nullptr);
        if (timings) {
            nlohmann::ordered_json list = nlohmann::ordered_json::array();
            for (const EditTiming& t : edits)
                list.push_back({{"command", t.command}, {"trees", t.trees}, {"ms", t.ms}});
            out["edits"] = std::move(list);
            out["edit_ms"] = {{"median", percentile(editMs, 0.5)}, {"p95", percentile(editMs, 0.95)}};
        }
        std::printf("%s\n", out.dump(2).c_str());
        return 0;
    }
    std::printf("replayed %zu commands of %s on %s%s%s\n", script.script->steps.size(), scriptPath.c_str(),
                scenePath.c_str(), outPath ? ", wrote " : "", outPath ? outPath->c_str() : "");
    for (const nlohmann::ordered_json& t : trees) {
        if (t.contains("deleted"))
            std::printf("  tree %u: deleted\n", t["id"].get<uint32_t>());
        else
            std::printf("  tree %u: hash %s, %zu branches, %zu triangles\n", t["id"].get<uint32_t>(),
                        t["hash"].get<std::string>().c_str(), t["branches"].get<size_t>(), t["triangles"].get<size_t>());
    }
    if (timings) {
        std::printf("growth and modeling per edit (expand, grow, mesh, leaves):\n");
        for (size_t i = 0; i < edits.size(); ++i)
            std::printf("  %zu %-16s %8.2f ms\n", i + 1, edits[i].command.c_str(), edits[i].ms);
        std::printf("  median %.2f ms, p95 %.2f ms over %zu edits\n", percentile(editMs, 0.5), percentile(editMs, 0.95),
                    edits.size());
    }
    return 0;
}

} // namespace sylva
