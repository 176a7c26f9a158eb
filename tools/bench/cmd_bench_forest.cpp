// sylva bench forest and sylva bench edit: the living forest's two speed targets (issue 5): a thousand
// scattered trees grown and meshed in a fresh process, and one volume edit turned into a regrown mesh.
#include "cli/cli_args.h"
#include "bench/bench_stats.h"
#include "cli/commands.h"

#include "engine/lod.h"
#include "growth/forest_grower.h"
#include "growth/scene/edit_command.h"
#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"

#include <nlohmann/json.hpp>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace sylva {

namespace {

const char* kForestUsage = R"(usage: sylva bench forest [--trees N] [--threads N] [--runs R] [--scene S] [--json]

Scatters N trees (default 1000) with the species mix of the first scatter of scenes/forest.json and
grows and meshes them with N threads (default 2). The headline figure is the first, cold build of the
process (fresh memory: page faults count); then R warm runs (default 3) on 1 and on 2 threads, and the
phases alone on one thread (growth, bark meshing, leaves), as medians.
  --json   {"seconds", "tree_count", "triangles", "bytes_per_tree", "seconds_1_thread",
            "seconds_2_threads", "page_faults", "growth_ms", "meshing_ms", "leaves_ms", ...}
)";

const char* kEditUsage = R"(usage: sylva bench edit [--edits N] [--scene S] [--json]

Picks the tree of scenes/forest.json's default species (its first) closest to 20,000 triangles and
times N volume edits (default 200; widths alternate): applyCommand of a setVolume, expandTree and
TreeBuilder::build, from the command to the mesh ready for upload. The first edit also makes the
scattered tree unique.
  --json   {"median_ms", "p95_ms", "triangles", "first_edit_ms", "apply_ms", "expand_ms", "build_ms", ...}
)";

using Clock = std::chrono::steady_clock;




long minorFaults()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_minflt;
}

template <class T>
size_t capacityBytes(const std::vector<T>& v)
{
    return v.capacity() * sizeof(T);
}

size_t resultBytes(const growth::TreeResult& r)
{
    return sizeof(growth::TreeResult) + capacityBytes(r.skeleton.branches) + capacityBytes(r.skeleton.nodes) +
           capacityBytes(r.bark.vertices) + capacityBytes(r.bark.indices) + capacityBytes(r.leaves);
}

bool loadForest(const CliArgs& args, const char* command, scene::Scene& out)
{
    std::string path = args.value("scene").value_or(findDataFile("scenes/forest.json"));
    scene::LoadResult loaded = scene::loadScene(path);
    if (!loaded.scene) {
        for (const scene::LoadError& e : loaded.errors)
            std::fprintf(stderr, "%s\n", scene::formatError(e).c_str());
        return false;
    }
    if (loaded.scene->scatter.empty() || loaded.scene->species.empty()) {
        std::fprintf(stderr, "sylva bench %s: %s has no scatter to take the species mix from\n", command, path.c_str());
        return false;
    }
    out = std::move(*loaded.scene);
    return true;
}

} // namespace

int runBenchForest(int argc, char** argv)
{
    CliArgs args(argc, argv, {"trees", "threads", "runs", "scene"}, {"json", "help"});
    if (args.flag("help")) {
        std::fputs(kForestUsage, stdout);
        return 0;
    }
    const int treeCount = int(args.integer("trees", 1000, 1, 100000));
    const int threads = int(args.integer("threads", 2, 1, 1024));
    const int runs = int(args.integer("runs", 3, 1, 100));
    if (!args.ok() || !args.positional().empty()) {
        std::fprintf(stderr, "sylva bench forest: %s\n\n%s", args.ok() ? "unexpected argument" : args.error().c_str(),
                     kForestUsage);
        return 2;
    }
    scene::Scene forest;
    if (!loadForest(args, "forest", forest))
        return 2;

    // N trees scattered as the default forest's scatter scatters them, on ground large enough for N.
    scene::Scene sc = forest;
    sc.trees.clear();
    sc.scatter.resize(1);
    scene::Scatter& s = sc.scatter[0];
    s.count = treeCount;
    s.exclude.clear();
    const double side = std::ceil(std::sqrt(double(treeCount) * s.minDistance * s.minDistance / 0.4));
    s.area = scene::Area{{0, 0}, {side, side}};
    sc.terrain.size = {side + 10, side + 10};
    auto t0 = Clock::now();
    scene::ExpandResult expanded = scene::expandScene(sc, "bench forest");
    const double expandSeconds = secondsSince(t0);
    if (!expanded.errors.empty()) {
        for (const scene::LoadError& e : expanded.errors)
            std::fprintf(stderr, "%s\n", scene::formatError(e).c_str());
        return 1;
    }
    std::vector<growth::TreeSpec> specs;
    specs.reserve(expanded.trees.size());
    for (scene::ExpandedTree& t : expanded.trees)
        specs.push_back(std::move(t.spec));

    // The headline: the first build of the process, into fresh result buffers.
    growth::ForestGrower grower;
    growth::ForestOptions options;
    options.threads = threads;
    std::vector<growth::TreeResult> results;
    const long faultsBefore = minorFaults();
    t0 = Clock::now();
    grower.grow(specs, results, options);
    const double coldSeconds = secondsSince(t0);
    const long pageFaults = minorFaults() - faultsBefore;

    size_t triangles = 0, barkTriangles = 0, leaves = 0, bytes = 0;
    for (const growth::TreeResult& r : results) {
        growth::TreeStats st = growth::statsOf(r);
        triangles += st.triangles;
        barkTriangles += r.bark.triangleCount();
        leaves += st.leaves;
        bytes += resultBytes(r);
    }

    // Warm runs on 1 and 2 threads (buffers reused, as a regrowing forest reuses them).
    std::vector<double> one, two;
    for (int run = 0; run < runs; ++run) {
        for (int n : {1, 2}) {
            growth::ForestOptions o;
            o.threads = n;
            auto start = Clock::now();
            grower.grow(specs, results, o);
            (n == 1 ? one : two).push_back(secondsSince(start));
        }
    }

    // The phases alone on one thread over the same trees.
    PhaseSeconds phases = timePhases(specs, results, runs);

    const double n = double(specs.size());
    const double growMs = 1000 * phases.growth, meshMs = 1000 * phases.meshing, leafMs = 1000 * phases.leaves;
    const double oneS = median(one), twoS = median(two);
    if (args.flag("json")) {
        nlohmann::ordered_json out;
        out["benchmark"] = "forest";
        out["tree_count"] = specs.size();
        out["threads"] = threads;
        out["seconds"] = coldSeconds;
        out["triangles"] = triangles;
        out["bark_triangles"] = barkTriangles;
        out["leaves"] = leaves;
        out["triangles_per_tree"] = double(triangles) / n;
        out["bytes_per_tree"] = double(bytes) / n;
        out["page_faults"] = pageFaults;
        out["page_fault_bytes"] = double(pageFaults) * 4096.0;
        out["expand_seconds"] = expandSeconds;
        out["runs"] = runs;
        out["seconds_1_thread"] = oneS;
        out["seconds_2_threads"] = twoS;
        out["speedup_2_threads"] = oneS / twoS;
        out["growth_ms"] = growMs;
        out["meshing_ms"] = meshMs;
        out["leaves_ms"] = leafMs;
        out["median_ms"] = 1000 * twoS;
        out["p95_ms"] = 1000 * percentile(two, 0.95);
        std::printf("%s\n", out.dump(2).c_str());
    } else {
        std::printf("bench forest: %zu trees, %.0f triangles per tree, %d thread(s)\n", specs.size(),
                    double(triangles) / n, threads);
        std::printf("  cold (first build of the process): %.3f s, %ld minor page faults (%.0f MB touched)\n",
                    coldSeconds, pageFaults, double(pageFaults) * 4096.0 / 1e6);
        std::printf("  warm, median of %d: 1 thread %.3f s, 2 threads %.3f s (x%.2f)\n", runs, oneS, twoS, oneS / twoS);
        std::printf("  one thread, all trees: growth %.0f ms, bark meshing %.0f ms, leaves %.0f ms\n", growMs, meshMs,
                    leafMs);
        std::printf("  %.0f bytes per tree in result buffers; expansion took %.1f ms\n", double(bytes) / n,
                    1000 * expandSeconds);
    }
    return 0;
}

int runBenchEdit(int argc, char** argv)
{
    CliArgs args(argc, argv, {"edits", "scene"}, {"json", "help"});
    if (args.flag("help")) {
        std::fputs(kEditUsage, stdout);
        return 0;
    }
    const int edits = int(args.integer("edits", 200, 2, 100000));
    if (!args.ok() || !args.positional().empty()) {
        std::fprintf(stderr, "sylva bench edit: %s\n\n%s", args.ok() ? "unexpected argument" : args.error().c_str(),
                     kEditUsage);
        return 2;
    }
    scene::Scene doc;
    if (!loadForest(args, "edit", doc))
        return 2;
    scene::ExpandResult expanded = scene::expandScene(doc);
    if (!expanded.errors.empty()) {
        for (const scene::LoadError& e : expanded.errors)
            std::fprintf(stderr, "%s\n", scene::formatError(e).c_str());
        return 2;
    }

    // The default species' tree closest to 20,000 triangles.
    const std::string& species = doc.species[0].name;
    growth::TreeBuilder builder;
    growth::TreeResult result;
    const scene::ExpandedTree* chosen = nullptr;
    size_t chosenTriangles = 0;
    for (const scene::ExpandedTree& t : expanded.trees) {
        if (t.species != species)
            continue;
        builder.build(t.spec, result);
        size_t tri = growth::statsOf(result).triangles;
        if (!chosen || std::abs(double(tri) - 20000) < std::abs(double(chosenTriangles) - 20000)) {
            chosen = &t;
            chosenTriangles = tri;
        }
    }
    if (!chosen) {
        std::fprintf(stderr, "sylva bench edit: no tree of species '%s'\n", species.c_str());
        return 2;
    }
    const uint32_t id = chosen->id;
    const growth::Volume& v0 = chosen->spec.volumes[0];
    const double wb = double(v0.wb);

    std::vector<double> total, applyMs, expandMs, buildMs, lodMs;
    size_t triangles = 0;
    for (int i = 0; i < edits; ++i) {
        // The bottom width alternates between 1.1 and 0.9 of its original, from the same volume's shape.
        scene::UniqueTreeResult unique = scene::uniqueTree(doc, id);
        scene::Frustum f = std::get<scene::Frustum>(unique.tree->volumes[0].shape);
        f.wb = wb * (i % 2 == 0 ? 1.1 : 0.9);
        const scene::Command command = scene::SetVolume{.tree = id, .volume = 0, .shape = f};

        auto t0 = Clock::now();
        scene::ApplyResult applied = scene::applyCommand(doc, command);
        auto t1 = Clock::now();
        scene::ExpandResult one = scene::expandTree(doc, id);
        auto t2 = Clock::now();
        if (!applied.ok || one.trees.size() != 1) {
            std::fprintf(stderr, "sylva bench edit: the edit failed: %s\n", scene::formatError(applied.error).c_str());
            return 1;
        }
        builder.build(one.trees[0].spec, result);
        auto t3 = Clock::now();
        // The renderer's simplified bark levels, which the window's worker computes before the swap.
        engine::SimplifiedBark simplified = engine::quickSimplifiedBark(
            {reinterpret_cast<const engine::MeshVertex*>(result.bark.vertices.data()), result.bark.vertices.size()},
            result.bark.indices);
        auto t4 = Clock::now();
        applyMs.push_back(1000 * std::chrono::duration<double>(t1 - t0).count());
        expandMs.push_back(1000 * std::chrono::duration<double>(t2 - t1).count());
        buildMs.push_back(1000 * std::chrono::duration<double>(t3 - t2).count());
        lodMs.push_back(1000 * std::chrono::duration<double>(t4 - t3).count());
        total.push_back(1000 * std::chrono::duration<double>(t4 - t0).count());
        triangles = std::max(triangles, growth::statsOf(result).triangles);
    }

    if (args.flag("json")) {
        nlohmann::ordered_json out;
        out["benchmark"] = "edit";
        out["tree"] = id;
        out["species"] = species;
        out["edits"] = edits;
        out["triangles"] = triangles;
        out["median_ms"] = median(total);
        out["p95_ms"] = percentile(total, 0.95);
        out["first_edit_ms"] = total[0];
        out["apply_ms"] = median(applyMs);
        out["expand_ms"] = median(expandMs);
        out["build_ms"] = median(buildMs);
        out["build_p95_ms"] = percentile(buildMs, 0.95);
        out["lod_ms"] = median(lodMs);
        std::printf("%s\n", out.dump(2).c_str());
    } else {
        std::printf("bench edit: tree %u ('%s', up to %zu triangles), %d setVolume edits\n", id, species.c_str(),
                    triangles, edits);
        std::printf("  edit to mesh: median %.3f ms, p95 %.3f ms (first edit, making it unique: %.3f ms)\n",
                    median(total), percentile(total, 0.95), total[0]);
        std::printf("  medians: applyCommand %.3f ms, expandTree %.3f ms, build %.3f ms, bark levels %.3f ms\n",
                    median(applyMs), median(expandMs), median(buildMs), median(lodMs));
    }
    return 0;
}

} // namespace sylva
