// sylva bench sketch: sketch edits on a large sketched tree (scenes/scripts/sketch/large_tree.json, about
// the thesis's largest), each timed from the command to the mesh ready for upload as the window's
// worker makes it: applyCommand, expandTree and the cached sketch mesher.
#include "bench/bench_stats.h"
#include "cli/cli_args.h"
#include "cli/command_table.h"

#include "growth/scene/command_json.h"
#include "growth/scene/edit_history.h"
#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"
#include "growth/sketch/branch_axis.h"
#include "growth/sketch/cut_stroke.h"
#include "growth/sketch/sketch_camera.h"
#include "growth/sketch/sketch_mesh.h"

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <functional>

namespace sylva {

namespace {

const char* kUsage = R"(usage: sylva bench sketch [--runs N] [--json]

Replays scenes/scripts/sketch/large_tree.json on scenes/scripts/sketch/canvas.json (one sketched tree of
about 7,900 branches) and times, N times each (default 20), from the command to the mesh ready for
upload: a cut that removes a limb's upper 60%, a prediction on a branch, a propagation from a branch
with 23 siblings, a spread of the whole tree (switching between the two rules), and the cut preview's
hit test for each point of a 100-point stroke moving across the tree. Each edit is undone (untimed)
before the next run, so every run starts from the same tree.
  --json   {"median_ms", "p95_ms", "branches", "triangles", "edits": [{"name", "median_ms", "p95_ms",
           "remeshed_branches", "branches_after"}], "hit_test": {...}}
)";

struct Bench {
    scene::Scene doc;
    scene::EditHistory history;
    sketch::SketchMesher mesher;
    growth::TreeResult result;
    uint32_t tree = 1;
};

struct EditFigures {
    std::string name;
    std::vector<double> ms, apply, expand, mesh; // milliseconds per run: all, and by phase
    size_t remeshed = 0, branchesAfter = 0;       // most remeshed in a run; branches after the edit
};

const sketch::SketchTree& sketchOf(const Bench& b) { return *b.doc.trees[0].sketch; }

sketch::SketchMeshStats rebuild(Bench& b, EditFigures* f = nullptr)
{
    auto t0 = BenchClock::now();
    scene::ExpandResult e = scene::expandTree(b.doc, b.tree);
    auto t1 = BenchClock::now();
    sketch::SketchMeshStats s = b.mesher.build(*e.trees[0].spec.sketch, e.trees[0].spec.seed, {}, b.result);
    if (f) {
        f->expand.push_back(millisecondsBetween(t0, t1));
        f->mesh.push_back(millisecondsSince(t1));
    }
    return s;
}

bool load(Bench& b)
{
    scene::LoadResult canvas = scene::loadScene(findDataFile("scenes/scripts/sketch/canvas.json"));
    if (!canvas.scene)
        return false;
    b.doc = *canvas.scene;
    const std::string path = findDataFile("scenes/scripts/sketch/large_tree.json");
    scene::ScriptLoadResult script = scene::loadScript(path, b.doc);
    for (const scene::LoadError& e : script.errors)
        std::fprintf(stderr, "%s\n", scene::formatError(e).c_str());
    if (!script.script)
        return false;
    for (const scene::ScriptStep& step : script.script->steps) {
        scene::ApplyResult r = scene::applyCommand(b.doc, step.command, {.file = path, .pointer = step.pointer});
        if (!r.ok) {
            std::fprintf(stderr, "%s\n", scene::formatError(r.error).c_str());
            return false;
        }
    }
    rebuild(b);
    return true;
}

// Times `command` from applyCommand to the mesh; undoes it afterwards (untimed).
bool timeEdit(Bench& b, const scene::Command& command, EditFigures& f)
{
    auto t0 = BenchClock::now();
    scene::ApplyResult r = b.history.apply(b.doc, command);
    if (!r.ok) {
        std::fprintf(stderr, "sylva bench sketch: %s failed: %s\n", f.name.c_str(), r.error.reason.c_str());
        return false;
    }
    f.apply.push_back(millisecondsSince(t0));
    sketch::SketchMeshStats s = rebuild(b, &f);
    f.ms.push_back(millisecondsSince(t0));
    f.remeshed = std::max(f.remeshed, s.remeshed);
    f.branchesAfter = s.branches;
    b.history.undo(b.doc);
    rebuild(b);
    return true;
}

sketch::SketchCamera worldView(const Bench& b) { return *sketchOf(b).view; } // the tree stands at the origin

// A 20-pixel stroke across branch `id` at normalized position t, in the first view.
std::vector<glm::dvec2> strokeAcross(const Bench& b, uint32_t id, double t)
{
    const sketch::SketchTree& s = sketchOf(b);
    sketch::Axis axis = sketch::axisOf(s.branches[size_t(sketch::findBranch(s, id))].shape->outline);
    sketch::CameraModel cam(worldView(b));
    glm::dvec2 at = cam.project(sketch::pointAt(axis, t)), ahead = cam.project(sketch::pointAt(axis, std::min(1.0, t + 0.05)));
    glm::dvec2 d = glm::normalize(ahead - at);
    glm::dvec2 across(-d.y, d.x);
    return {at - 10.0 * across, at + 10.0 * across};
}

// The first branch with `siblings` or more siblings that has children of its own, or the trunk.
uint32_t branchWithSiblings(const Bench& b, size_t siblings)
{
    const sketch::SketchTree& s = sketchOf(b);
    std::vector<std::vector<int>> children = sketch::childrenOf(s);
    for (size_t p = 0; p < s.branches.size(); ++p)
        if (children[p].size() > siblings)
            for (int c : children[p])
                if (!children[size_t(c)].empty() && s.branches[size_t(c)].parent != 0)
                    return s.branches[size_t(c)].id;
    return 0;
}

struct HitFigures {
    std::vector<double> ms;
    double beginMs = 0;
};

HitFigures timeHitTest(const Bench& b, int runs)
{
    HitFigures h;
    sketch::StrokeHitTest hits;
    for (int r = 0; r < runs; ++r) {
        auto t0 = BenchClock::now();
        hits.begin(sketchOf(b), worldView(b));
        h.beginMs = millisecondsSince(t0);
        for (int i = 0; i < 100; ++i) {
            glm::dvec2 p(340.0 + 6.0 * i, 150.0 + 4.0 * i);
            auto t1 = BenchClock::now();
            hits.add(p);
            volatile int crossings = hits.target().crossings;
            (void)crossings;
            h.ms.push_back(millisecondsSince(t1));
        }
    }
    return h;
}

nlohmann::ordered_json editJson(const EditFigures& f)
{
    return {{"name", f.name},
            {"median_ms", median(f.ms)},
            {"p95_ms", percentile(f.ms, 0.95)},
            {"apply_ms", median(f.apply)},
            {"expand_ms", median(f.expand)},
            {"mesh_ms", median(f.mesh)},
            {"remeshed_branches", f.remeshed},
            {"branches_after", f.branchesAfter}};
}

void print(const Bench& b, const std::vector<EditFigures>& edits, const HitFigures& hit, bool json)
{
    std::vector<double> all;
    for (const EditFigures& f : edits)
        all.insert(all.end(), f.ms.begin(), f.ms.end());
    const size_t branches = sketchOf(b).branches.size(), triangles = b.result.bark.triangleCount();
    if (json) {
        nlohmann::ordered_json out = {{"benchmark", "sketch"}, {"branches", branches}, {"triangles", triangles},
                                      {"median_ms", median(all)}, {"p95_ms", percentile(all, 0.95)}};
        out["edits"] = nlohmann::ordered_json::array();
        for (const EditFigures& f : edits)
            out["edits"].push_back(editJson(f));
        out["hit_test"] = {{"median_ms", median(hit.ms)}, {"p95_ms", percentile(hit.ms, 0.95)}, {"begin_ms", hit.beginMs}};
        std::printf("%s\n", out.dump(2).c_str());
        return;
    }
    std::printf("bench sketch: %zu branches, %zu triangles; all edits: median %.3f ms, p95 %.3f ms\n", branches,
                triangles, median(all), percentile(all, 0.95));
    for (const EditFigures& f : edits)
        std::printf("  %-10s median %.3f ms, p95 %.3f ms (apply %.3f, expand %.3f, mesh %.3f), %zu branches "
                    "remeshed, %zu after\n",
                    f.name.c_str(), median(f.ms), percentile(f.ms, 0.95), median(f.apply), median(f.expand),
                    median(f.mesh), f.remeshed, f.branchesAfter);
    std::printf("  hit test   median %.4f ms, p95 %.4f ms per stroke point (begin %.3f ms)\n", median(hit.ms),
                percentile(hit.ms, 0.95), hit.beginMs);
}

} // namespace

int runBenchSketch(int argc, char** argv)
{
    CliArgs args(argc, argv, {"runs"}, {"json", "help"});
    if (args.flag("help"))
        return printHelp(kUsage);
    int runs = int(args.integer("runs", 20, 1, 100000));
    if (!args.ok() || !args.positional().empty())
        return usageError("bench sketch", args.ok() ? "unexpected argument" : args.error(), kUsage);
    Bench b;
    if (!load(b))
        return 2;
    const uint32_t limb = 1, twig = branchWithSiblings(b, 20);
    using Make = std::function<scene::Command(int)>;
    auto edit = [&](scene::SketchOp op) {
        scene::SketchEdit e;
        e.tree = b.tree;
        e.op = op;
        return e;
    };
    const std::vector<std::pair<std::string, Make>> plan = {
        {"cut", [&](int) { scene::SketchEdit e = edit(scene::SketchOp::Stroke); e.camera = worldView(b); e.points = strokeAcross(b, limb, 0.4); return scene::Command(e); }},
        {"predict", [&](int) { scene::SketchEdit e = edit(scene::SketchOp::Predict); e.branch = twig; return scene::Command(e); }},
        {"propagate", [&](int) { scene::SketchEdit e = edit(scene::SketchOp::Propagate); e.branch = twig; return scene::Command(e); }},
        {"spread", [&](int i) { scene::SketchEdit e = edit(scene::SketchOp::Spread); e.rule = i % 2 ? sketch::SpreadRule::Bounded : sketch::SpreadRule::Thesis; return scene::Command(e); }},
    };
    std::vector<EditFigures> figures;
    for (const auto& [name, make] : plan) {
        EditFigures f;
        f.name = name;
        for (int i = 0; i < runs; ++i)
            if (!timeEdit(b, make(i), f))
                return 1;
        figures.push_back(std::move(f));
    }
    print(b, figures, timeHitTest(b, runs), args.flag("json"));
    return 0;
}

} // namespace sylva
