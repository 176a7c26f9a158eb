// sylva replay: applies an edit script to a scene headlessly, through the same commands and history
// the window uses (growth/scene/edit_command.h), and reports the trees it touched.
#include "cli_args.h"
#include "commands.h"
#include "grow_report.h"

#include "growth/scene/command_json.h"
#include "growth/scene/edit_history.h"
#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"
#include "growth/scene/scene_save.h"
#include "growth/tree_hash.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <set>

namespace sylva {

namespace {

const char* kReplayUsage = R"(usage: sylva replay SCENE SCRIPT [-o OUT.json [--in-place]] [--json]

Applies the edit commands of SCRIPT (a sylva-script file: scenes/README.md, Edit scripts) to SCENE, in
order, with undo and redo, and prints each tree the commands touched: its id and the 64-bit hash of
the tree as it now grows (the hash `sylva grow --json` prints for it), or that it was deleted.
  -o OUT.json   write the edited scene there (atomically); OUT may be SCENE only with --in-place
  --in-place    allow -o to name SCENE itself
  --json        print {"trees": [{"id", "hash", "species", "branches", "leaves", "triangles"} or
                {"id", "deleted": true}], "commands": N, "file": OUT or null}
Exit codes: 0 ok, 2 bad input (a bad scene or script, a command that does not apply), 1 a failed write.
)";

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
    CliArgs args(argc, argv, {"o"}, {"json", "in-place", "help"});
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
    }

    if (outPath) {
        scene::WriteResult w = scene::saveScene(doc, *outPath);
        if (!w.ok) {
            std::fprintf(stderr, "sylva replay: cannot write %s: %s\n", outPath->c_str(), w.error.c_str());
            return 1;
        }
    }

    nlohmann::ordered_json trees = nlohmann::ordered_json::array();
    growth::TreeBuilder builder;
    growth::TreeResult result;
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
    return 0;
}

} // namespace sylva
