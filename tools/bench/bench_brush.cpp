// sylva bench brush: one paint stroke on the default forest, timed from the brushStroke command to every
// tree it placed grown at full detail and ready for upload (the scene's expansion diffed to find them,
// then grown by growth::ForestGrower on all cores), and their simplified bark levels after.
#include "bench/bench_scene.h"
#include "bench/bench_stats.h"
#include "bench/process_usage.h"
#include "cli/command_table.h"

#include "engine/lod.h"
#include "grown/render_scene.h"
#include "growth/forest_grower.h"
#include "growth/scene/edit_history.h"
#include "growth/scene/expand.h"
#include "growth/scene/paint.h"
#include "growth/scene/scene_load.h"

#include <nlohmann/json.hpp>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/parallel_for.h>

#include <cstdio>
#include <thread>

namespace sylva {

namespace {

const char* kUsage = R"(usage: sylva bench brush [--runs N] [--threads N] [--scene S] [--json]

Paints one stroke across the southern edge of scenes/forest.json (radius 9 m, 2100 trees per hectare, 2.5 m
apart, the first scatter's species mix as unique trees): about 200 trees. Each run times, from the
brushStroke command, applying it, expanding the scene and diffing it against the expansion before
(changedTrees) to find the new trees, and growing them all at full detail with ForestGrower
(`ms`); then the renderer's simplified bark levels of every new tree (simplifiedBark, in parallel:
`lod_ms`; quickSimplifiedBark, what an edited tree gets: `quick_lod_ms`). The stroke is undone between
runs. The first run is the process's cold one (fresh result buffers; its minor page faults are given);
then N warm runs (default 10). --threads N (default: every core) limits oneTBB.
  --json   {"trees", "median_ms", "p95_ms", "lod_ms", "lod_p95_ms", "quick_lod_ms", "cold_ms", "cold_lod_ms",
            "cold_page_faults", "apply_ms", "expand_ms", "grow_ms", "triangles", "threads", "runs"}
)";

struct Figures {
    int runs = 10, threads = 0;
    size_t trees = 0, triangles = 0;
    std::vector<double> total, apply, expand, grow, lod, quickLod;
    long coldFaults = 0;
};

scene::Stroke benchStroke(const scene::Scene& forest)
{
    scene::Stroke s;
    s.kind = scene::StrokeKind::Paint;
    s.path = {{-95, -92}, {-30, -90}, {30, -93}, {95, -91}};
    s.radius = 9;
    s.falloff = 0.5;
    s.density = 2100;
    s.minDistance = 2.5;
    s.species = forest.scatter[0].species;
    s.firstId = scene::nextFreeId(forest);
    s.seed = 7;
    return s;
}

// One run: the command, the diff, the growth; then the levels.
bool run(scene::Scene& doc, const std::vector<scene::ExpandedTree>& before, const scene::Stroke& stroke,
         growth::ForestGrower& grower, std::vector<growth::TreeResult>& results, const growth::ForestOptions& options,
         Figures& f)
{
    scene::EditHistory history;
    auto t0 = BenchClock::now();
    scene::ApplyResult applied = history.apply(doc, scene::BrushStroke{stroke});
    auto t1 = BenchClock::now();
    scene::ExpandResult after = scene::expandScene(doc);
    std::vector<uint32_t> changed = scene::changedTrees(before, after.trees);
    std::vector<growth::TreeSpec> specs;
    for (const scene::ExpandedTree& t : after.trees)
        if (std::binary_search(changed.begin(), changed.end(), t.id))
            specs.push_back(t.spec);
    auto t2 = BenchClock::now();
    if (!applied.ok || !after.errors.empty()) {
        std::fprintf(stderr, "sylva bench brush: the stroke failed: %s\n", scene::formatError(applied.error).c_str());
        return false;
    }
    grower.grow(specs, results, options);
    auto t3 = BenchClock::now();
    std::vector<engine::SimplifiedBark> levels(results.size());
    // The levels as the window's worker computes them (the bark's implied triangles written into scratch).
    auto simplify = [&](bool quick) {
        tbb::parallel_for(size_t(0), results.size(), [&](size_t i) {
            const engine::TreeMeshDesc mesh = meshDesc(results[i]);
            levels[i] = quick ? engine::quickSimplifiedBark(mesh) : engine::simplifiedBark(mesh);
        });
    };
    simplify(false);
    auto t4 = BenchClock::now();
    simplify(true);
    auto t5 = BenchClock::now();
    f.apply.push_back(millisecondsBetween(t0, t1));
    f.expand.push_back(millisecondsBetween(t1, t2));
    f.grow.push_back(millisecondsBetween(t2, t3));
    f.total.push_back(millisecondsBetween(t0, t3));
    f.lod.push_back(millisecondsBetween(t3, t4));
    f.quickLod.push_back(millisecondsBetween(t4, t5));
    f.trees = specs.size();
    f.triangles = 0;
    for (const growth::TreeResult& r : results)
        f.triangles += growth::statsOf(r).triangles;
    history.undo(doc);
    return true;
}

void print(const Figures& f, bool json)
{
    // The first run is the cold one; the figures are over the warm runs after it.
    auto warm = [](const std::vector<double>& v) { return std::vector<double>(v.begin() + 1, v.end()); };
    if (json) {
        const nlohmann::ordered_json out = {
            {"benchmark", "brush"},
            {"trees", f.trees},
            {"triangles", f.triangles},
            {"threads", f.threads},
            {"runs", f.runs},
            {"median_ms", median(warm(f.total))},
            {"p95_ms", percentile(warm(f.total), 0.95)},
            {"lod_ms", median(warm(f.lod))},
            {"lod_p95_ms", percentile(warm(f.lod), 0.95)},
            {"quick_lod_ms", median(warm(f.quickLod))},
            {"cold_ms", f.total[0]},
            {"cold_lod_ms", f.lod[0]},
            {"cold_page_faults", f.coldFaults},
            {"apply_ms", median(warm(f.apply))},
            {"expand_ms", median(warm(f.expand))},
            {"grow_ms", median(warm(f.grow))},
        };
        std::printf("%s\n", out.dump(2).c_str());
        return;
    }
    std::printf("bench brush: a stroke of %zu trees (%zu triangles), %d thread(s)\n", f.trees, f.triangles, f.threads);
    std::printf("  command to all grown: median %.1f ms, p95 %.1f ms (apply %.2f, expand and diff %.2f, grow %.1f)\n",
                median(warm(f.total)), percentile(warm(f.total), 0.95), median(warm(f.apply)), median(warm(f.expand)),
                median(warm(f.grow)));
    std::printf("  simplified bark: %.1f ms (p95 %.1f); quick levels %.1f ms\n", median(warm(f.lod)),
                percentile(warm(f.lod), 0.95), median(warm(f.quickLod)));
    std::printf("  cold (first run): %.1f ms, levels %.1f ms, %ld minor page faults\n", f.total[0], f.lod[0], f.coldFaults);
}

} // namespace

int runBenchBrush(int argc, char** argv)
{
    CliArgs args(argc, argv, {"runs", "threads", "scene"}, {"json", "help"});
    if (args.flag("help"))
        return printHelp(kUsage);
    Figures f;
    f.runs = int(args.integer("runs", 10, 1, 1000));
    f.threads = int(args.integer("threads", 0, 0, 1024));
    if (!args.ok() || !args.positional().empty())
        return usageError("bench brush", args.ok() ? "unexpected argument" : args.error(), kUsage);
    std::optional<scene::Scene> forest = loadBenchForest(args, "brush");
    if (!forest)
        return 2;
    const int threads = f.threads > 0 ? f.threads : int(std::thread::hardware_concurrency());
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(std::max(1, threads)));
    f.threads = threads;
    scene::Scene doc = *forest;
    const std::vector<scene::ExpandedTree> before = scene::expandScene(doc).trees;
    const scene::Stroke stroke = benchStroke(doc);
    growth::ForestGrower grower;
    growth::ForestOptions options;
    options.threads = f.threads;
    std::vector<growth::TreeResult> results;
    const long faults = minorPageFaults();
    for (int r = 0; r <= f.runs; ++r) {
        if (!run(doc, before, stroke, grower, results, options, f))
            return 1;
        if (r == 0)
            f.coldFaults = minorPageFaults() - faults;
    }
    print(f, args.flag("json"));
    return 0;
}

} // namespace sylva
