// A scene loaded, expanded and grown: the app layer's shared starting point for grow, render, view
// and export. Trees that share a template (species variants) share one grown result.
#pragma once

#include "growth/scene/expand.h"
#include "growth/scene/scene.h"
#include "growth/scene/tile.h"
#include "growth/tree_builder.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace sylva {

// What `sylva grow` reports of one grown result, when the result itself is not kept.
struct ResultSummary {
    growth::TreeStats stats;
    uint64_t hash = 0;         // growth::hashTree
    uint64_t skeletonHash = 0; // growth::hashSkeleton: moved by growth only, never by a mesh format
};

struct GrownScene {
    std::string path;
    scene::Scene scene;
    std::vector<scene::ExpandedTree> trees;    // sorted by id
    std::vector<growth::TreeResult> results;   // one per distinct template (empty unless keepResults)
    std::vector<ResultSummary> summaries;      // one per distinct template (empty if keepResults)
    std::vector<double> seconds;               // build time of each result
    std::vector<size_t> resultOfTree;          // trees[i] is drawn with results[resultOfTree[i]]
    double growSeconds = 0;                    // wall time of the whole parallel growth
    int threads = 0;                           // worker threads used
};

struct GrowSceneOptions {
    int threads = 0;         // 0: all cores
    int steps = -1;          // stop growth after this many steps (negative: full growth)
    int64_t onlyTree = -1;   // grow only the tree with this id
    // Grow only the trees whose bases stand in this tile (sylva grow/export --tile; docs/tiles.md).
    std::optional<scene::TileChoice> tile;
    bool progress = true;    // a progress bar on stderr when it is a terminal
    // Keep every grown result (render, view, export); false: summarize each and drop its mesh, so memory
    // holds one tree per thread (sylva grow). The scene's work estimate is checked against the budget
    // for that use before anything is expanded (growth/scene/work_estimate.h).
    bool keepResults = true;
    // Called after each grown tree from a worker thread (never concurrently with itself).
    std::function<void(size_t done, size_t total)> onProgress;
};

// Loads, validates, expands and grows `path`. On bad input returns false and fills `errors` with
// lines "file: /pointer: reason" (the caller exits with code 2).
bool growScene(const std::string& path, const GrowSceneOptions& options, GrownScene& out,
               std::vector<std::string>& errors);

} // namespace sylva
