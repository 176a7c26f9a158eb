// sylva bench species: a species template edit turned into every one of its trees regrown and ready
// for upload, as the window does it (LiveForest: the scene re-expanded on a worker, the changed trees
// regrown as oneTBB tasks nearest the camera first, each with its quick bark levels), headless.
#include "bench/bench_scene.h"
#include "bench/bench_stats.h"
#include "cli/command_table.h"
#include "grown/live_forest.h"
#include "grown/render_scene.h"

#include "growth/scene/edit_command.h"
#include "growth/scene/scene_load.h"

#include <nlohmann/json.hpp>

#include <tbb/info.h>

#include <algorithm>
#include <cstdio>
#include <mutex>

namespace sylva {

namespace {

const char* kUsage = R"(usage: sylva bench species [--species NAME] [--edits N] [--threads N] [--scene S] [--json]

Grows the scene (default scenes/forest.json), then edits species NAME (default: the scene's first) N
times (default 12): its first volume template's bottom width alternately 1.1 and 1/1.1 times the
original, one setSpecies command each, applied through LiveForest as the window applies it (without a
renderer; the viewpoint is the scene's first camera). Times each edit from the command to every one of
its trees regrown with its quick bark levels, ready for upload, on N threads (default all cores):
the nearest one to the camera (first_tree_ms) and the last (median_ms, p95_ms); nearest_first counts
the edits whose first tree ready was the nearest.
  --json   {"median_ms", "p95_ms", "first_tree_ms", "first_tree_p95_ms", "trees", "nearest_first", ...}
)";

struct SpeciesFigures {
    std::string species;
    int edits = 0, threads = 0;
    size_t trees = 0;
    std::vector<double> last, first; // milliseconds from the command, per edit
    int nearestFirst = 0;            // edits whose first finished tree was the nearest changed one
};

// The tree nearest `from` among `ids`.
uint32_t nearestOf(const GrownScene& grown, const std::vector<uint32_t>& ids, glm::dvec3 from)
{
    uint32_t best = ids.front();
    double bestDistance = INFINITY;
    for (const scene::ExpandedTree& t : grown.trees) {
        const double d = glm::length(t.position - from);
        if (d < bestDistance && std::find(ids.begin(), ids.end(), t.id) != ids.end()) {
            best = t.id;
            bestDistance = d;
        }
    }
    return best;
}

bool timeEdits(GrownScene& grown, SpeciesFigures& f, glm::dvec3 viewpoint)
{
    LiveForestOptions options;
    options.threads = f.threads;
    LiveForest live(grown, nullptr, options);
    live.setViewpoint(viewpoint);
    std::vector<std::pair<uint32_t, BenchClock::time_point>> ready;
    live.setReadyListener([&](uint32_t id, BenchClock::time_point when) { ready.emplace_back(id, when); });
    const scene::Species original = *scene::findSpecies(grown.scene, f.species);
    for (int i = 0; i < f.edits; ++i) {
        scene::Species edited = original;
        const double k = i % 2 == 0 ? 1.1 : 1 / 1.1;
        edited.volumes[0].bottomWidth.min *= k;
        edited.volumes[0].bottomWidth.max *= k;
        ready.clear();
        const BenchClock::time_point t0 = BenchClock::now();
        if (std::string error = live.apply(scene::SetSpecies{edited}); !error.empty()) {
            std::fprintf(stderr, "sylva bench species: the edit failed: %s\n", error.c_str());
            return false;
        }
        live.wait();
        if (ready.empty()) {
            std::fprintf(stderr, "sylva bench species: the edit regrew no tree\n");
            return false;
        }
        auto [firstAt, lastAt] = std::minmax_element(ready.begin(), ready.end(),
                                                     [](const auto& a, const auto& b) { return a.second < b.second; });
        std::vector<uint32_t> ids;
        for (const auto& r : ready)
            ids.push_back(r.first);
        const uint32_t nearest = nearestOf(grown, ids, viewpoint);
        auto nearestAt = std::find_if(ready.begin(), ready.end(), [&](const auto& r) { return r.first == nearest; });
        f.first.push_back(millisecondsBetween(t0, nearestAt->second));
        f.last.push_back(millisecondsBetween(t0, lastAt->second));
        f.nearestFirst += firstAt->first == nearest ? 1 : 0;
        f.trees = ready.size();
        while (live.pending() > 0) // swap in, as the next frames would (a frame takes about 16 MiB)
            live.update(0);
    }
    return true;
}

void print(const SpeciesFigures& f, bool json)
{
    if (json) {
        nlohmann::ordered_json out;
        out["benchmark"] = "species";
        out["species"] = f.species;
        out["trees"] = f.trees;
        out["edits"] = f.edits;
        out["threads"] = f.threads;
        out["median_ms"] = median(f.last);
        out["p95_ms"] = percentile(f.last, 0.95);
        out["first_tree_ms"] = median(f.first);
        out["first_tree_p95_ms"] = percentile(f.first, 0.95);
        out["nearest_first"] = f.nearestFirst;
        std::printf("%s\n", out.dump(2).c_str());
        return;
    }
    std::printf("species edit of '%s' (%zu trees), %d edits on %d threads:\n", f.species.c_str(), f.trees, f.edits,
                f.threads);
    std::printf("  all trees ready: median %.1f ms, p95 %.1f ms\n", median(f.last), percentile(f.last, 0.95));
    std::printf("  nearest tree ready: median %.2f ms, p95 %.2f ms; the first ready in %d of %d edits\n",
                median(f.first), percentile(f.first, 0.95), f.nearestFirst, f.edits);
}

} // namespace

int runBenchSpecies(int argc, char** argv)
{
    CliArgs args(argc, argv, {"edits", "scene", "species", "threads"}, {"json", "help"});
    if (args.flag("help"))
        return printHelp(kUsage);
    SpeciesFigures f;
    f.edits = int(args.integer("edits", 12, 2, 10000));
    f.threads = int(args.integer("threads", tbb::info::default_concurrency(), 1, 1024));
    if (!args.ok() || !args.positional().empty())
        return usageError("bench species", args.ok() ? "unexpected argument" : args.error(), kUsage);
    std::optional<scene::Scene> doc = loadBenchScene(args);
    if (!doc)
        return 2;
    f.species = args.value("species").value_or(doc->species.empty() ? "" : doc->species[0].name);
    if (!scene::findSpecies(*doc, f.species)) {
        std::fprintf(stderr, "sylva bench species: the scene has no species '%s'\n", f.species.c_str());
        return 2;
    }
    GrownScene grown;
    std::vector<std::string> errors;
    const std::string path = args.value("scene").value_or(findDataFile("scenes/forest.json"));
    GrowSceneOptions options;
    options.progress = false;
    if (!growScene(path, options, grown, errors)) {
        for (const std::string& e : errors)
            std::fprintf(stderr, "%s\n", e.c_str());
        return 2;
    }
    const std::optional<engine::Camera> camera = sceneCamera(grown, "");
    if (!timeEdits(grown, f, camera ? glm::dvec3(camera->position) : glm::dvec3(0)))
        return 1;
    print(f, args.flag("json"));
    return 0;
}

} // namespace sylva
