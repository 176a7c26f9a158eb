// sylva grow: grows a scene's trees in parallel (one oneTBB task per distinct tree, results merged by
// tree id) and reports each one.
#include "cli_args.h"
#include "commands.h"
#include "grow_report.h"

#include "growth/forest_grower.h"
#include "growth/tree_hash.h"
#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"

#include <tbb/info.h>

#include <chrono>
#include <cstdio>
#include <unordered_map>

namespace sylva {

namespace {

const char* kGrowUsage = R"(usage: sylva grow SCENE [--tree ID] [--threads N] [--steps K] [--json | --summary]

Grows every tree of SCENE (or only tree ID) and prints, per tree: id, species, branches, internodes,
leaves, vertices, triangles, a 64-bit hash of the result and the milliseconds it took.
  --tree ID     grow only the tree with this id
  --threads N   worker threads (default: all cores)
  --steps K     stop growth after K steps (growth animation frames)
  --json        print one JSON object: {"trees": [{"id", "branches", "internodes", "leaves",
                "vertices", "triangles", "hash", ...}], "seconds": ...}
  --summary     print the totals line only
Trees that share a species variant are grown once and reported with that template's figures.
)";

} // namespace

int runGrow(int argc, char** argv)
{
    CliArgs args(argc, argv, {"tree", "threads", "steps"}, {"json", "summary", "help"});
    if (args.flag("help")) {
        std::fputs(kGrowUsage, stdout);
        return 0;
    }
    int64_t treeId = args.integer("tree", -1, 0, UINT32_MAX);
    int threads = int(args.integer("threads", 0, 1, 1024));
    int steps = int(args.integer("steps", -1, 0, 1000000));
    if (!args.ok() || args.positional().size() != 1) {
        std::fprintf(stderr, "sylva grow: %s\n\n%s", args.ok() ? "expected one SCENE" : args.error().c_str(),
                     kGrowUsage);
        return 2;
    }
    const std::string& path = args.positional()[0];

    scene::LoadResult loaded = scene::loadScene(path);
    if (!loaded.scene) {
        for (const scene::LoadError& e : loaded.errors)
            std::fprintf(stderr, "%s\n", scene::formatError(e).c_str());
        return 2;
    }
    scene::ExpandResult expanded = scene::expandScene(*loaded.scene, path);
    if (!expanded.errors.empty()) {
        for (const scene::LoadError& e : expanded.errors)
            std::fprintf(stderr, "%s\n", scene::formatError(e).c_str());
        return 2;
    }
    std::vector<scene::ExpandedTree>& trees = expanded.trees;
    if (treeId >= 0) {
        std::erase_if(trees, [&](const scene::ExpandedTree& t) { return t.id != uint32_t(treeId); });
        if (trees.empty()) {
            std::fprintf(stderr, "%s: no tree with id %lld\n", path.c_str(), (long long)treeId);
            return 2;
        }
    }

    // Trees that share a grown template (species variants) are grown once.
    std::vector<growth::TreeSpec> specs;
    std::vector<size_t> specOfTree(trees.size());
    std::unordered_map<uint64_t, size_t> specOfTemplate;
    for (size_t i = 0; i < trees.size(); ++i) {
        auto [it, inserted] = specOfTemplate.try_emplace(trees[i].templateKey, specs.size());
        if (inserted)
            specs.push_back(trees[i].spec);
        specOfTree[i] = it->second;
    }

    growth::ForestOptions options;
    options.threads = threads;
    options.build.maxSteps = steps;
    ProgressBar bar("growing");
    options.progress = [&](growth::ForestProgress p) { bar.update(p.done, p.total); };
    std::vector<growth::TreeResult> results;
    std::vector<double> seconds;
    auto t0 = std::chrono::steady_clock::now();
    growth::ForestGrower().grow(specs, results, options, &seconds);
    double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    bar.finish();

    std::vector<TreeReport> reports(trees.size());
    for (size_t i = 0; i < trees.size(); ++i) {
        const growth::TreeResult& r = results[specOfTree[i]];
        reports[i].id = trees[i].id;
        reports[i].species = trees[i].species;
        reports[i].stats = growth::statsOf(r);
        reports[i].hash = growth::hashTree(r);
        reports[i].milliseconds = 1000.0 * seconds[specOfTree[i]];
        reports[i].variant = trees[i].variant;
    }
    int usedThreads = threads > 0 ? threads : tbb::info::default_concurrency();
    if (args.flag("json"))
        printTreeJson(reports, total, usedThreads);
    else if (args.flag("summary"))
        printTreeSummary(reports, total, usedThreads);
    else
        printTreeTable(reports, total, usedThreads);
    return 0;
}

} // namespace sylva
