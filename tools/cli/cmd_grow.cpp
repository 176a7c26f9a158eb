// sylva grow: grows a scene's trees in parallel (one oneTBB task per distinct tree, results merged by
// tree id) and reports each one.
#include "cli/cli_args.h"
#include "cli/command_table.h"
#include "cli/grow_report.h"
#include "cli/tile_option.h"

#include "grown/grown_scene.h"

#include <cstdio>

namespace sylva {

namespace {

const char* kGrowUsage = R"(usage: sylva grow SCENE [--tree ID] [--tile I/N | --tile X0,Z0,X1,Z1] [--threads N] [--steps K]
                  [--json | --summary]

Grows every tree of SCENE (or only tree ID) and prints, per tree: id, species, branches, internodes,
leaves, vertices, triangles, a 64-bit hash of the result and the milliseconds it took.
  --tree ID     grow only the tree with this id
  --tile I/N    grow only the trees whose bases stand in tile I (0 to N-1) of the terrain cut into N
                (docs/tiles.md); the tiles of any N together hold every tree exactly once
  --tile X0,Z0,X1,Z1  grow only the trees whose bases stand in [X0, X1) x [Z0, Z1), metres
  --threads N   worker threads (default: all cores)
  --steps K     stop growth after K steps (growth animation frames)
  --json        print one JSON object: {"trees": [{"id", "branches", "internodes", "leaves",
                "vertices", "triangles", "hash", "skeleton_hash", ...}], "seconds": ...}
  --summary     print the totals line only
Trees that share a species variant are grown once and reported with that template's figures. Each
tree's mesh is dropped once it is counted, so memory holds one tree per thread whatever the count; a
scene beyond the work budget (scenes/README.md, "Limits") is refused before anything grows.
)";

} // namespace

int runGrow(int argc, char** argv)
{
    CliArgs args(argc, argv, {"tree", "tile", "threads", "steps"}, {"json", "summary", "help"});
    if (args.flag("help")) {
        std::fputs(kGrowUsage, stdout);
        return 0;
    }
    int64_t treeId = args.integer("tree", -1, 0, UINT32_MAX);
    int threads = int(args.integer("threads", 0, 1, 1024));
    int steps = int(args.integer("steps", -1, 0, 1000000));
    std::optional<scene::TileChoice> tile;
    std::string tileError;
    if (!args.ok() || !readTileOption(args, tile, tileError) || args.positional().size() != 1) {
        const std::string problem = !args.ok() ? args.error() : !tileError.empty() ? tileError : "expected one SCENE";
        std::fprintf(stderr, "sylva grow: %s\n\n%s", problem.c_str(), kGrowUsage);
        return 2;
    }
    const std::string& path = args.positional()[0];

    GrownScene grown;
    std::vector<std::string> errors;
    GrowSceneOptions options;
    options.threads = threads;
    options.steps = steps;
    options.onlyTree = treeId;
    options.tile = tile;
    options.keepResults = false; // each tree is summarized and its mesh dropped: memory holds one per thread
    if (!growScene(path, options, grown, errors)) {
        for (const std::string& e : errors)
            std::fprintf(stderr, "%s\n", e.c_str());
        return 2;
    }
    const std::vector<scene::ExpandedTree>& trees = grown.trees;
    // Statistics and hashes per grown result: trees sharing a template share them.
    std::vector<TreeReport> reports(trees.size());
    for (size_t i = 0; i < trees.size(); ++i) {
        const ResultSummary& summary = grown.summaries[grown.resultOfTree[i]];
        reports[i].id = trees[i].id;
        reports[i].species = trees[i].species;
        reports[i].stats = summary.stats;
        reports[i].hash = summary.hash;
        reports[i].skeletonHash = summary.skeletonHash;
        reports[i].milliseconds = 1000.0 * grown.seconds[grown.resultOfTree[i]];
        reports[i].variant = trees[i].variant;
    }
    if (args.flag("json"))
        printTreeJson(reports, grown.growSeconds, grown.threads);
    else if (args.flag("summary"))
        printTreeSummary(reports, grown.growSeconds, grown.threads);
    else
        printTreeTable(reports, grown.growSeconds, grown.threads);
    return 0;
}

} // namespace sylva
