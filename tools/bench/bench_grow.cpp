// sylva bench grow: growth and meshing speed of one species, steady state, as medians of several runs.
#include "bench/bench_scene.h"
#include "bench/bench_stats.h"
#include "cli/command_table.h"

#include "growth/forest_grower.h"
#include "growth/rng.h"
#include "growth/scene/expand.h"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace sylva {

namespace {

const char* kUsage = R"(usage: sylva bench grow [--scene S] [--species NAME] [--trees N] [--threads N] [--runs R] [--json]

Grows N distinct trees of one species (default: the first species of scenes/forest.json) R times
after a warm-up run and reports steady-state trees per second, milliseconds per tree (median and
95th percentile), output triangles per second, meshing alone, and the first tree of the process.
)";

struct GrowFigures {
    int trees = 0, threads = 1, runs = 1;
    std::string species;
    double firstTreeMs = 0;
    size_t triangles = 0, barkTriangles = 0;
    std::vector<double> runSeconds, treeMs;
    PhaseSeconds phases;
};

// The species --species names (default the scene's first); nullptr after printing why not.
const scene::Species* chooseSpecies(const CliArgs& args, const scene::Scene& sc)
{
    if (sc.species.empty()) {
        std::fprintf(stderr, "sylva bench grow: the scene has no species to benchmark\n");
        return nullptr;
    }
    std::optional<std::string> name = args.value("species");
    if (!name)
        return &sc.species[0];
    if (const scene::Species* s = scene::findSpecies(sc, *name))
        return s;
    std::fprintf(stderr, "sylva bench grow: the scene has no species '%s'\n", name->c_str());
    return nullptr;
}

// N distinct trees of the species, seeded like scattered trees.
std::vector<growth::TreeSpec> speciesTrees(const scene::Scene& sc, const scene::Species& species, int count)
{
    std::vector<growth::TreeSpec> specs(static_cast<size_t>(count));
    for (int i = 0; i < count; ++i) {
        growth::TreeSpec& s = specs[size_t(i)];
        s.seed = growth::hash64(sc.seed, uint64_t(i) + 1);
        s.volumes = scene::speciesVolumes(species, s.seed);
        s.branchBudget = sc.branchBudget;
    }
    return specs;
}

void measure(const std::vector<growth::TreeSpec>& specs, GrowFigures& f)
{
    auto t0 = BenchClock::now();
    { // the first tree of the process: cold caches, fresh buffers
        growth::TreeBuilder builder;
        growth::TreeResult result;
        builder.build(specs[0], result);
    }
    f.firstTreeMs = 1000.0 * secondsSince(t0);
    growth::ForestGrower forest;
    growth::ForestOptions options;
    options.threads = f.threads;
    std::vector<growth::TreeResult> results;
    std::vector<double> seconds;
    forest.grow(specs, results, options, &seconds); // warm-up: buffers and pages touched once
    for (const growth::TreeResult& r : results) {
        f.triangles += growth::statsOf(r).triangles;
        f.barkTriangles += r.bark.triangleCount();
    }
    for (int run = 0; run < f.runs; ++run) {
        auto start = BenchClock::now();
        forest.grow(specs, results, options, &seconds);
        f.runSeconds.push_back(secondsSince(start));
        for (double s : seconds)
            f.treeMs.push_back(1000.0 * s);
    }
    f.phases = timePhases(specs, results, f.runs); // the phases alone, on one thread
}

void print(const GrowFigures& f, bool json)
{
    const double n = double(f.trees), runMedian = median(f.runSeconds);
    const double treesPerSecond = n / runMedian, trianglesPerSecond = double(f.triangles) / runMedian;
    const double meshTps = double(f.barkTriangles) / f.phases.meshing;
    const double growMs = 1000.0 * f.phases.growth / n, meshMs = 1000.0 * f.phases.meshing / n,
                 leafMs = 1000.0 * f.phases.leaves / n;
    if (json) {
        const nlohmann::ordered_json out = {
            {"benchmark", "grow"},
            {"species", f.species},
            {"trees", f.trees},
            {"threads", f.threads},
            {"runs", f.runs},
            {"trees_per_second", treesPerSecond},
            {"median_ms", median(f.treeMs)},
            {"p95_ms", percentile(f.treeMs, 0.95)},
            {"triangles_per_tree", double(f.triangles) / n},
            {"triangles_per_second", trianglesPerSecond},
            {"triangles_per_second_per_thread", trianglesPerSecond / f.threads},
            {"meshing_triangles_per_second", meshTps},
            {"first_tree_ms", f.firstTreeMs},
            {"growth_ms_per_tree", growMs},
            {"meshing_ms_per_tree", meshMs},
            {"leaves_ms_per_tree", leafMs},
            {"run_seconds", f.runSeconds},
        };
        std::printf("%s\n", out.dump(2).c_str());
        return;
    }
    std::printf("bench grow: %d trees of '%s', %d thread(s), median of %d runs\n", f.trees, f.species.c_str(),
                f.threads, f.runs);
    std::printf("  %.0f trees/s, %.3f ms per tree (p95 %.3f ms), %.0f triangles per tree\n", treesPerSecond,
                median(f.treeMs), percentile(f.treeMs, 0.95), double(f.triangles) / n);
    std::printf("  %.2f M output triangles/s (%.2f M per thread)\n", trianglesPerSecond / 1e6,
                trianglesPerSecond / 1e6 / f.threads);
    std::printf("  one thread, per tree: growth %.3f ms, bark meshing %.3f ms (%.1f M triangles/s), leaves %.3f ms\n",
                growMs, meshMs, meshTps / 1e6, leafMs);
    std::printf("  first tree of the process: %.3f ms\n", f.firstTreeMs);
}

} // namespace

int runBenchGrow(int argc, char** argv)
{
    CliArgs args(argc, argv, {"scene", "species", "trees", "threads", "runs"}, {"json", "help"});
    if (args.flag("help"))
        return printHelp(kUsage);
    GrowFigures f;
    f.trees = int(args.integer("trees", 200, 1, 1000000));
    f.threads = int(args.integer("threads", 1, 1, 1024));
    f.runs = int(args.integer("runs", 5, 1, 1000));
    if (!args.ok() || !args.positional().empty())
        return usageError("bench grow", args.ok() ? "unexpected argument" : args.error(), kUsage);
    std::optional<scene::Scene> sc = loadBenchScene(args);
    const scene::Species* species = sc ? chooseSpecies(args, *sc) : nullptr;
    if (!species)
        return 2;
    f.species = species->name;
    measure(speciesTrees(*sc, *species, f.trees), f);
    print(f, args.flag("json"));
    return 0;
}

} // namespace sylva
