// sylva bench: speed figures as medians of several runs (these machines are shared and noisy).
#include "cli/cli_args.h"
#include "bench/bench_stats.h"
#include "cli/commands.h"

#include "growth/forest_grower.h"
#include "growth/rng.h"
#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"

#include <nlohmann/json.hpp>
#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace sylva {

namespace {

const char* kBenchUsage = R"(usage: sylva bench grow|forest|edit|render [options] [--json]

  grow      growth and meshing speed of one species (below)
  forest    a cold build of a scattered forest (--trees N, --threads N)
  edit      from a volume edit to the regrown mesh, median and 95th percentile
  render    frame times of a scene (sylva bench render --help)

usage: sylva bench grow [--scene S] [--species NAME] [--trees N] [--threads N] [--runs R] [--json]

Grows N distinct trees of one species (default: the first species of scenes/forest.json) R times
after a warm-up run and reports steady-state trees per second, milliseconds per tree (median and
95th percentile), output triangles per second, meshing alone, and the first tree of the process.
)";

using Clock = std::chrono::steady_clock;




int benchGrow(int argc, char** argv)
{
    CliArgs args(argc, argv, {"scene", "species", "trees", "threads", "runs"}, {"json", "help"});
    if (args.flag("help")) {
        std::fputs(kBenchUsage, stdout);
        return 0;
    }
    int treeCount = int(args.integer("trees", 200, 1, 1000000));
    int threads = int(args.integer("threads", 1, 1, 1024));
    int runs = int(args.integer("runs", 5, 1, 1000));
    if (!args.ok() || !args.positional().empty()) {
        std::fprintf(stderr, "sylva bench grow: %s\n\n%s", args.ok() ? "unexpected argument" : args.error().c_str(),
                     kBenchUsage);
        return 2;
    }
    std::string scenePath = args.value("scene").value_or(findDataFile("scenes/forest.json"));
    scene::LoadResult loaded = scene::loadScene(scenePath);
    if (!loaded.scene) {
        for (const scene::LoadError& e : loaded.errors)
            std::fprintf(stderr, "%s\n", scene::formatError(e).c_str());
        return 2;
    }
    const scene::Scene& sc = *loaded.scene;
    if (sc.species.empty()) {
        std::fprintf(stderr, "%s: the scene has no species to benchmark\n", scenePath.c_str());
        return 2;
    }
    const scene::Species* species = &sc.species[0];
    if (std::optional<std::string> name = args.value("species")) {
        species = nullptr;
        for (const scene::Species& s : sc.species)
            if (s.name == *name)
                species = &s;
        if (!species) {
            std::fprintf(stderr, "%s: no species '%s'\n", scenePath.c_str(), name->c_str());
            return 2;
        }
    }

    // N distinct trees of the species, seeded like scattered trees.
    std::vector<growth::TreeSpec> specs(static_cast<size_t>(treeCount));
    for (int i = 0; i < treeCount; ++i) {
        growth::TreeSpec& s = specs[size_t(i)];
        s.seed = growth::hash64(sc.seed, uint64_t(i) + 1);
        s.volumes = scene::speciesVolumes(*species, s.seed);
        s.branchBudget = sc.branchBudget;
    }

    // The first tree of the process: cold caches, fresh buffers.
    auto t0 = Clock::now();
    {
        growth::TreeBuilder builder;
        growth::TreeResult result;
        builder.build(specs[0], result);
    }
    double firstTreeMs = 1000.0 * secondsSince(t0);

    growth::ForestGrower forest;
    growth::ForestOptions options;
    options.threads = threads;
    std::vector<growth::TreeResult> results;
    std::vector<double> seconds;
    forest.grow(specs, results, options, &seconds); // warm-up: buffers and pages touched once

    size_t triangles = 0, barkTriangles = 0;
    for (const growth::TreeResult& r : results) {
        triangles += growth::statsOf(r).triangles;
        barkTriangles += r.bark.triangleCount();
    }

    std::vector<double> runSeconds, treeMs;
    for (int run = 0; run < runs; ++run) {
        auto start = Clock::now();
        forest.grow(specs, results, options, &seconds);
        runSeconds.push_back(secondsSince(start));
        for (double s : seconds)
            treeMs.push_back(1000.0 * s);
    }

    // The phases alone, on one thread: growth, bark meshing, leaves.
    PhaseSeconds phases = timePhases(specs, results, runs);

    double runMedian = median(runSeconds);
    double treesPerSecond = double(treeCount) / runMedian;
    double trianglesPerSecond = double(triangles) / runMedian;
    double meshTps = double(barkTriangles) / phases.meshing;
    double growMs = 1000.0 * phases.growth / treeCount, meshMs = 1000.0 * phases.meshing / treeCount,
           leafMs = 1000.0 * phases.leaves / treeCount;

    if (args.flag("json")) {
        nlohmann::ordered_json out;
        out["benchmark"] = "grow";
        out["species"] = species->name;
        out["trees"] = treeCount;
        out["threads"] = threads;
        out["runs"] = runs;
        out["trees_per_second"] = treesPerSecond;
        out["median_ms"] = median(treeMs);
        out["p95_ms"] = percentile(treeMs, 0.95);
        out["triangles_per_tree"] = double(triangles) / treeCount;
        out["triangles_per_second"] = trianglesPerSecond;
        out["triangles_per_second_per_thread"] = trianglesPerSecond / threads;
        out["meshing_triangles_per_second"] = meshTps;
        out["first_tree_ms"] = firstTreeMs;
        out["growth_ms_per_tree"] = growMs;
        out["meshing_ms_per_tree"] = meshMs;
        out["leaves_ms_per_tree"] = leafMs;
        out["run_seconds"] = runSeconds;
        std::printf("%s\n", out.dump(2).c_str());
    } else {
        std::printf("bench grow: %d trees of '%s', %d thread(s), median of %d runs\n", treeCount,
                    species->name.c_str(), threads, runs);
        std::printf("  %.0f trees/s, %.3f ms per tree (p95 %.3f ms), %.0f triangles per tree\n", treesPerSecond,
                    median(treeMs), percentile(treeMs, 0.95), double(triangles) / treeCount);
        std::printf("  %.2f M output triangles/s (%.2f M per thread)\n", trianglesPerSecond / 1e6,
                    trianglesPerSecond / 1e6 / threads);
        std::printf("  one thread, per tree: growth %.3f ms, bark meshing %.3f ms (%.1f M triangles/s), leaves %.3f ms\n",
                    growMs, meshMs, meshTps / 1e6, leafMs);
        std::printf("  first tree of the process: %.3f ms\n", firstTreeMs);
    }
    return 0;
}

} // namespace

int runBench(int argc, char** argv)
{
    if (argc >= 2 && std::string(argv[1]) == "grow")
        return benchGrow(argc - 1, argv + 1);
    if (argc >= 2 && std::string(argv[1]) == "render")
        return runBenchRender(argc - 1, argv + 1);
    if (argc >= 2 && std::string(argv[1]) == "forest")
        return runBenchForest(argc - 1, argv + 1);
    if (argc >= 2 && std::string(argv[1]) == "edit")
        return runBenchEdit(argc - 1, argv + 1);
    if (argc >= 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
        std::fputs(kBenchUsage, stdout);
        return 0;
    }
    std::fprintf(stderr, "sylva bench: expected a benchmark name: grow, forest, edit or render\n\n%s", kBenchUsage);
    return 2;
}

} // namespace sylva
