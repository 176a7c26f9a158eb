// sylva bench forest: a scattered forest grown and meshed by a fresh process. The headline is the
// cold build (fresh memory: its page faults are reported with it); warm runs and the phases follow.
#include "bench/bench_scene.h"
#include "bench/bench_stats.h"
#include "bench/process_usage.h"
#include "cli/command_table.h"

#include "growth/forest_grower.h"
#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

namespace sylva {

namespace {

const char* kUsage = R"(usage: sylva bench forest [--trees N] [--threads N] [--runs R] [--scene S] [--json]

Scatters N trees (default 1000) with the species mix of the first scatter of scenes/forest.json and
grows and meshes them with N threads (default 2). The headline figure is the first, cold build of the
process (fresh memory: page faults count); then R warm runs (default 3) on 1 and on 2 threads, and the
phases alone on one thread (growth, bark meshing, leaves), as medians.
  --json   {"seconds", "tree_count", "triangles", "bytes_per_tree", "bytes_per_tree_parts" (skeleton,
            bark_vertices, bark_tubes, leaves), "seconds_1_thread",
            "seconds_2_threads", "page_faults", "growth_ms", "meshing_ms", "leaves_ms", ...}
)";

template <class T>
size_t capacityBytes(const std::vector<T>& v)
{
    return v.capacity() * sizeof(T);
}

size_t resultBytes(const growth::TreeResult& r)
{
    return sizeof(growth::TreeResult) + capacityBytes(r.skeleton.branches) + capacityBytes(r.skeleton.nodes) +
           capacityBytes(r.bark.vertices) + capacityBytes(r.bark.tubes) + capacityBytes(r.leaves);
}

struct ForestFigures {
    int threads = 2, runs = 3;
    size_t trees = 0, triangles = 0, barkTriangles = 0, leaves = 0, bytes = 0;
    size_t skeletonBytes = 0, vertexBytes = 0, tubeBytes = 0, leafBytes = 0; // the parts of `bytes`
    double expandSeconds = 0, coldSeconds = 0;
    long pageFaults = 0;
    std::vector<double> oneThread, twoThreads;
    PhaseSeconds phases;
};

// N trees scattered as the scene's first scatter scatters them, on ground large enough for N.
std::optional<std::vector<growth::TreeSpec>> scatterTrees(scene::Scene sc, int count, ForestFigures& f)
{
    sc.trees.clear();
    sc.scatter.resize(1);
    scene::Scatter& s = sc.scatter[0];
    s.count = count;
    s.exclude.clear();
    const double side = std::ceil(std::sqrt(double(count) * s.minDistance * s.minDistance / 0.4));
    s.area = scene::Area{{0, 0}, {side, side}};
    sc.terrain.size = {side + 10, side + 10};
    auto t0 = BenchClock::now();
    scene::ExpandResult expanded = scene::expandScene(sc, "bench forest");
    f.expandSeconds = secondsSince(t0);
    for (const scene::LoadError& e : expanded.errors)
        std::fprintf(stderr, "%s\n", scene::formatError(e).c_str());
    if (!expanded.errors.empty())
        return std::nullopt;
    std::vector<growth::TreeSpec> specs;
    specs.reserve(expanded.trees.size());
    for (scene::ExpandedTree& t : expanded.trees)
        specs.push_back(std::move(t.spec));
    return specs;
}

void measure(const std::vector<growth::TreeSpec>& specs, ForestFigures& f)
{
    // The headline: the first build of the process, into fresh result buffers.
    growth::ForestGrower grower;
    growth::ForestOptions options;
    options.threads = f.threads;
    std::vector<growth::TreeResult> results;
    const long faultsBefore = minorPageFaults();
    auto t0 = BenchClock::now();
    grower.grow(specs, results, options);
    f.coldSeconds = secondsSince(t0);
    f.pageFaults = minorPageFaults() - faultsBefore;
    f.trees = specs.size();
    for (const growth::TreeResult& r : results) {
        growth::TreeStats st = growth::statsOf(r);
        f.triangles += st.triangles;
        f.barkTriangles += r.bark.triangleCount();
        f.leaves += st.leaves;
        f.bytes += resultBytes(r);
        f.skeletonBytes += capacityBytes(r.skeleton.branches) + capacityBytes(r.skeleton.nodes);
        f.vertexBytes += capacityBytes(r.bark.vertices);
        f.tubeBytes += capacityBytes(r.bark.tubes);
        f.leafBytes += capacityBytes(r.leaves);
    }
    // Warm runs on 1 and 2 threads (buffers reused, as a regrowing forest reuses them).
    for (int run = 0; run < f.runs; ++run)
        for (int n : {1, 2}) {
            growth::ForestOptions o;
            o.threads = n;
            auto start = BenchClock::now();
            grower.grow(specs, results, o);
            (n == 1 ? f.oneThread : f.twoThreads).push_back(secondsSince(start));
        }
    f.phases = timePhases(specs, results, f.runs); // the phases alone on one thread over the same trees
}

void printJson(const ForestFigures& f)
{
    const double n = double(f.trees), oneS = median(f.oneThread), twoS = median(f.twoThreads);
    const nlohmann::ordered_json out = {
        {"benchmark", "forest"},
        {"tree_count", f.trees},
        {"threads", f.threads},
        {"seconds", f.coldSeconds},
        {"triangles", f.triangles},
        {"bark_triangles", f.barkTriangles},
        {"leaves", f.leaves},
        {"triangles_per_tree", double(f.triangles) / n},
        {"bytes_per_tree", double(f.bytes) / n},
        {"bytes_per_tree_parts", {{"skeleton", double(f.skeletonBytes) / n}, {"bark_vertices", double(f.vertexBytes) / n},
                                  {"bark_tubes", double(f.tubeBytes) / n}, {"leaves", double(f.leafBytes) / n}}},
        {"page_faults", f.pageFaults},
        {"page_fault_bytes", double(f.pageFaults) * 4096.0},
        {"expand_seconds", f.expandSeconds},
        {"runs", f.runs},
        {"seconds_1_thread", oneS},
        {"seconds_2_threads", twoS},
        {"speedup_2_threads", oneS / twoS},
        {"growth_ms", 1000 * f.phases.growth},
        {"meshing_ms", 1000 * f.phases.meshing},
        {"leaves_ms", 1000 * f.phases.leaves},
        {"median_ms", 1000 * twoS},
        {"p95_ms", 1000 * percentile(f.twoThreads, 0.95)},
    };
    std::printf("%s\n", out.dump(2).c_str());
}

void printText(const ForestFigures& f)
{
    const double n = double(f.trees), oneS = median(f.oneThread), twoS = median(f.twoThreads);
    std::printf("bench forest: %zu trees, %.0f triangles per tree, %d thread(s)\n", f.trees, double(f.triangles) / n,
                f.threads);
    std::printf("  cold (first build of the process): %.3f s, %ld minor page faults (%.0f MB touched)\n",
                f.coldSeconds, f.pageFaults, double(f.pageFaults) * 4096.0 / 1e6);
    std::printf("  warm, median of %d: 1 thread %.3f s, 2 threads %.3f s (x%.2f)\n", f.runs, oneS, twoS, oneS / twoS);
    std::printf("  one thread, all trees: growth %.0f ms, bark meshing %.0f ms, leaves %.0f ms\n",
                1000 * f.phases.growth, 1000 * f.phases.meshing, 1000 * f.phases.leaves);
    std::printf("  %.0f bytes per tree in result buffers; expansion took %.1f ms\n", double(f.bytes) / n,
                1000 * f.expandSeconds);
}

} // namespace

int runBenchForest(int argc, char** argv)
{
    CliArgs args(argc, argv, {"trees", "threads", "runs", "scene"}, {"json", "help"});
    if (args.flag("help"))
        return printHelp(kUsage);
    ForestFigures f;
    const int treeCount = int(args.integer("trees", 1000, 1, 100000));
    f.threads = int(args.integer("threads", 2, 1, 1024));
    f.runs = int(args.integer("runs", 3, 1, 100));
    if (!args.ok() || !args.positional().empty())
        return usageError("bench forest", args.ok() ? "unexpected argument" : args.error(), kUsage);
    std::optional<scene::Scene> forest = loadBenchForest(args, "forest");
    if (!forest)
        return 2;
    std::optional<std::vector<growth::TreeSpec>> specs = scatterTrees(*forest, treeCount, f);
    if (!specs)
        return 1;
    measure(*specs, f);
    args.flag("json") ? printJson(f) : printText(f);
    return 0;
}

} // namespace sylva
