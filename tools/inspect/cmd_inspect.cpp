// sylva inspect: every branch of a scene's trees as JSON (docs/sketch-model.md, "Inspecting a tree"):
// what other tools and the tests read trees through.
#include "cli/cli_args.h"
#include "cli/command_table.h"
#include "inspect/inspect_fill.h"

#include "growth/sketch/branch_info.h"
#include "growth/sketch/shape_ratio.h"
#include "growth/tree_builder.h"
#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace sylva {

namespace {

using Json = nlohmann::ordered_json;

const char* kInspectUsage = R"(usage: sylva inspect SCENE [--tree ID] --json
       sylva inspect SCENE --fill [--tree ID] [--json]

Prints every branch of SCENE's explicit trees (or of tree ID alone, scattered trees too) as one JSON
object: {"trees": [{"id", "kind" ("sketched" or "grown"), "branchCount", "triangles", "leaves",
"branches": [{"id", "parent", "kind", "position", "length", "baseRadius", "baseDirection", "azimuth",
"children", ...}]}]}. Sketched trees add "spread", "spreadRule", "prediction" and, per branch,
"sightAzimuth" (degrees from the first view's sight vector around the parent) and "drawnLength"; a
sketched tree with volumes adds "grownBranches" (the branches its volumes grew on the sketch's).
Positions are normalized arc lengths on the parent, lengths and radii metres, angles degrees.

--fill measures how each tree fills its growth volumes instead: orthographic silhouettes of its bark
and leaf blades at 10 cm per pixel from azimuths 0, 45, 90 and 135 degrees (tree-local). Per volume:
fill (the share of its outline above the bare trunk covered), gaps (1 - fill) and the least covered
0.5 m slice along its axis; per tree: spill (the share of the silhouette outside every volume). Text,
or with --json {"file", "trees": [{"id", "pixel", "spill", "volumes": [{"volume", "name", "fill",
"gaps", "minSlice", "minSliceIndex", "slices"}], "views": [{"azimuth", "spill", "volumes"}]}]}.
)";

Json vec(glm::dvec3 v) { return Json::array({v.x, v.y, v.z}); }

Json branchJson(const sketch::BranchInfo& b)
{
    Json o = Json::object();
    o["id"] = b.id;
    o["parent"] = b.parent;
    o["kind"] = b.kind;
    o["position"] = b.position;
    o["length"] = b.length;
    o["baseRadius"] = b.baseRadius;
    o["baseDirection"] = vec(b.baseDirection);
    o["azimuth"] = b.azimuth;
    o["children"] = b.children;
    if (b.sightAzimuth)
        o["sightAzimuth"] = *b.sightAzimuth;
    if (b.drawnLength)
        o["drawnLength"] = *b.drawnLength;
    return o;
}

Json treeJson(const scene::ExpandedTree& t, const growth::TreeResult& r)
{
    Json o = Json::object();
    o["id"] = t.id;
    const sketch::SketchTree* sk = t.spec.sketch.get();
    o["kind"] = sk ? "sketched" : "grown";
    std::vector<sketch::BranchInfo> infos = sk ? sketch::describeSketch(*sk) : sketch::describeSkeleton(r.skeleton);
    o["branchCount"] = infos.size();
    o["triangles"] = r.bark.triangleCount();
    o["predictedTriangles"] = growth::triangleCount(std::span(r.bark.tubes).last(r.predictedTubes));
    o["leaves"] = r.leaves.size();
    if (sk && !t.spec.volumes.empty()) // both methods: the branches the volumes grew on the sketch's
        o["grownBranches"] = r.skeleton.branches.size() - sk->branches.size();
    if (sk) {
        o["spread"] = sk->spread;
        o["spreadRule"] = sk->spreadRule == sketch::SpreadRule::Thesis ? "thesis" : "bounded";
        if (sk->prediction.branch != sketch::kNoParent)
            o["prediction"] = Json{{"branch", sk->prediction.branch},
                                   {"shape", sketch::shapeName(sk->prediction.shape)},
                                   {"fresh", sk->prediction.fresh}};
    }
    Json branches = Json::array();
    for (const sketch::BranchInfo& b : infos)
        branches.push_back(branchJson(b));
    o["branches"] = std::move(branches);
    return o;
}

// The names an explicit tree gives its volumes (empty strings where it gives none).
std::vector<std::string> volumeNames(const scene::Scene& s, uint32_t id)
{
    std::vector<std::string> names;
    for (const scene::Tree& t : s.trees)
        if (t.id == id)
            for (const scene::Volume& v : t.volumes)
                names.push_back(v.name.value_or(""));
    return names;
}

} // namespace

int runInspect(int argc, char** argv)
{
    CliArgs args(argc, argv, {"tree"}, {"json", "fill", "help"});
    if (args.flag("help"))
        return printHelp(kInspectUsage);
    int64_t treeId = args.integer("tree", -1, 0, UINT32_MAX);
    if (!args.ok() || args.positional().size() != 1 || !(args.flag("json") || args.flag("fill")))
        return usageError("inspect", !args.ok() ? args.error() : args.positional().size() != 1 ? "expected one SCENE" : "--json or --fill is required",
                          kInspectUsage);
    scene::LoadResult loaded = scene::loadScene(args.positional()[0]);
    for (const scene::LoadError& e : loaded.errors)
        std::fprintf(stderr, "%s\n", scene::formatError(e).c_str());
    if (!loaded.scene)
        return 2;
    std::vector<uint32_t> ids;
    if (treeId >= 0)
        ids.push_back(uint32_t(treeId));
    else
        for (const scene::Tree& t : loaded.scene->trees)
            ids.push_back(t.id);
    const bool fill = args.flag("fill");
    Json trees = Json::array();
    std::string text;
    growth::TreeBuilder builder;
    growth::TreeResult result;
    for (uint32_t id : ids) {
        scene::ExpandResult e = scene::expandTree(*loaded.scene, id, args.positional()[0]);
        for (const scene::LoadError& err : e.errors)
            std::fprintf(stderr, "%s\n", scene::formatError(err).c_str());
        if (!e.errors.empty() || e.trees.empty())
            return 2;
        builder.build(e.trees[0].spec, result);
        if (!fill) {
            trees.push_back(treeJson(e.trees[0], result));
            continue;
        }
        growth::CrownFill f = growth::measureCrownFill(growth::fillGeometryOf(result, builder.grower().spec()));
        std::vector<std::string> names = volumeNames(*loaded.scene, id);
        if (args.flag("json"))
            trees.push_back(fillJson(id, f, names));
        else
            text += fillText(id, f, names);
    }
    if (fill && !args.flag("json")) {
        std::fputs(text.c_str(), stdout);
        return 0;
    }
    Json out{{"file", args.positional()[0]}, {"trees", std::move(trees)}};
    std::printf("%s\n", out.dump(1).c_str());
    return 0;
}

} // namespace sylva
