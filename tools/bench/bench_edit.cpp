// sylva bench edit: one volume edit turned into a regrown mesh ready for upload, as the window's
// worker does it: applyCommand, expandTree, TreeBuilder::build and the quick bark levels.
#include "bench/bench_scene.h"
#include "bench/bench_stats.h"
#include "cli/command_table.h"

#include "engine/lod.h"
#include "grown/render_scene.h"
#include "growth/scene/edit_command.h"
#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sylva {

namespace {

const char* kUsage = R"(usage: sylva bench edit [--edits N] [--scene S] [--json]

Picks the tree of scenes/forest.json's default species (its first) closest to 20,000 triangles and
times N volume edits (default 200; widths alternate): applyCommand of a setVolume, expandTree and
TreeBuilder::build, from the command to the mesh ready for upload. The first edit also makes the
scattered tree unique.
  --json   {"median_ms", "p95_ms", "triangles", "first_edit_ms", "apply_ms", "expand_ms", "build_ms", ...}
)";

struct EditFigures {
    uint32_t tree = 0;
    std::string species;
    int edits = 0;
    size_t triangles = 0;
    std::vector<double> total, apply, expand, build, lod; // milliseconds per edit
};

// The default species' tree closest to 20,000 triangles, or nothing.
std::optional<scene::ExpandedTree> chooseTree(const scene::Scene& doc)
{
    scene::ExpandResult expanded = scene::expandScene(doc);
    for (const scene::LoadError& e : expanded.errors)
        std::fprintf(stderr, "%s\n", scene::formatError(e).c_str());
    std::optional<scene::ExpandedTree> chosen;
    size_t chosenTriangles = 0;
    growth::TreeBuilder builder;
    growth::TreeResult result;
    for (const scene::ExpandedTree& t : expanded.trees) {
        if (t.species != doc.species[0].name)
            continue;
        builder.build(t.spec, result);
        size_t tri = growth::statsOf(result).triangles;
        if (!chosen || std::abs(double(tri) - 20000) < std::abs(double(chosenTriangles) - 20000)) {
            chosen = t;
            chosenTriangles = tri;
        }
    }
    return chosen;
}

// One edit: the bottom width alternates between 1.1 and 0.9 of its original, from the same shape.
bool timeEdit(scene::Scene& doc, double wb, int i, EditFigures& f, growth::TreeBuilder& builder,
              growth::TreeResult& result)
{
    scene::UniqueTreeResult unique = scene::uniqueTree(doc, f.tree);
    scene::Frustum shape = std::get<scene::Frustum>(unique.tree->volumes[0].shape);
    shape.wb = wb * (i % 2 == 0 ? 1.1 : 0.9);
    const scene::Command command = scene::SetVolume{.tree = f.tree, .volume = 0, .shape = shape};
    auto t0 = BenchClock::now();
    scene::ApplyResult applied = scene::applyCommand(doc, command);
    auto t1 = BenchClock::now();
    scene::ExpandResult one = scene::expandTree(doc, f.tree);
    auto t2 = BenchClock::now();
    if (!applied.ok || one.trees.size() != 1) {
        std::fprintf(stderr, "sylva bench edit: the edit failed: %s\n", scene::formatError(applied.error).c_str());
        return false;
    }
    builder.build(one.trees[0].spec, result);
    auto t3 = BenchClock::now();
    // The renderer's simplified bark levels, which the window's worker computes before the swap.
    engine::SimplifiedBark simplified = engine::quickSimplifiedBark(meshDesc(result));
    auto t4 = BenchClock::now();
    f.apply.push_back(millisecondsBetween(t0, t1));
    f.expand.push_back(millisecondsBetween(t1, t2));
    f.build.push_back(millisecondsBetween(t2, t3));
    f.lod.push_back(millisecondsBetween(t3, t4));
    f.total.push_back(millisecondsBetween(t0, t4));
    f.triangles = std::max(f.triangles, growth::statsOf(result).triangles);
    return true;
}

void print(const EditFigures& f, bool json)
{
    if (json) {
        const nlohmann::ordered_json out = {
            {"benchmark", "edit"},
            {"tree", f.tree},
            {"species", f.species},
            {"edits", f.edits},
            {"triangles", f.triangles},
            {"median_ms", median(f.total)},
            {"p95_ms", percentile(f.total, 0.95)},
            {"first_edit_ms", f.total[0]},
            {"apply_ms", median(f.apply)},
            {"expand_ms", median(f.expand)},
            {"build_ms", median(f.build)},
            {"build_p95_ms", percentile(f.build, 0.95)},
            {"lod_ms", median(f.lod)},
        };
        std::printf("%s\n", out.dump(2).c_str());
        return;
    }
    std::printf("bench edit: tree %u ('%s', up to %zu triangles), %d setVolume edits\n", f.tree, f.species.c_str(),
                f.triangles, f.edits);
    std::printf("  edit to mesh: median %.3f ms, p95 %.3f ms (first edit, making it unique: %.3f ms)\n",
                median(f.total), percentile(f.total, 0.95), f.total[0]);
    std::printf("  medians: applyCommand %.3f ms, expandTree %.3f ms, build %.3f ms, bark levels %.3f ms\n",
                median(f.apply), median(f.expand), median(f.build), median(f.lod));
}

} // namespace

int runBenchEdit(int argc, char** argv)
{
    CliArgs args(argc, argv, {"edits", "scene"}, {"json", "help"});
    if (args.flag("help"))
        return printHelp(kUsage);
    EditFigures f;
    f.edits = int(args.integer("edits", 200, 2, 100000));
    if (!args.ok() || !args.positional().empty())
        return usageError("bench edit", args.ok() ? "unexpected argument" : args.error(), kUsage);
    std::optional<scene::Scene> doc = loadBenchForest(args, "edit");
    if (!doc)
        return 2;
    std::optional<scene::ExpandedTree> chosen = chooseTree(*doc);
    if (!chosen) {
        std::fprintf(stderr, "sylva bench edit: no tree of species '%s'\n", doc->species[0].name.c_str());
        return 2;
    }
    f.tree = chosen->id;
    f.species = doc->species[0].name;
    growth::TreeBuilder builder;
    growth::TreeResult result;
    for (int i = 0; i < f.edits; ++i)
        if (!timeEdit(*doc, double(chosen->spec.volumes[0].wb), i, f, builder, result))
            return 1;
    print(f, args.flag("json"));
    return 0;
}

} // namespace sylva
