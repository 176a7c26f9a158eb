// The work a scene implies, bounded from above from the Document alone, before anything is expanded or
// grown (scenes/README.md, "Limits"; docs/forest.md, "Work estimate"): how many trees it stands, how
// many distinct results growing it builds (a species with variants grows each template once), and an
// upper bound on each tree's branches, leaves, vertices, triangles and bytes, taken from the growth
// parameters that bound the grower (bud counts, maxLevel, the branch budget, the volume count) and
// from what the bark mesher and leaf placement make of each branch at most.
//
// Costs no more than the Document's size: scatters and paint strokes are counted, never placed.
// The bound is loose (a grown tree is typically 2 to 10 times smaller) but never below the truth.
#pragma once

#include "load_error.h"
#include "scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace scene {

// An upper bound on one grown tree, or the sum of such bounds. Counts saturate at 2^62.
struct TreeWork {
    uint64_t branches = 0;
    uint64_t leaves = 0;
    uint64_t vertices = 0;  // bark vertices plus four per leaf card, as `sylva grow` counts them
    uint64_t triangles = 0; // bark triangles plus two per leaf card
    uint64_t bytes = 0;     // its grown result (skeleton, bark, leaves) as a scene holds it
    uint64_t peakBytes = 0; // the result plus the builder's working buffers while it grows
    bool operator==(const TreeWork&) const = default;
};

// One source of trees in the Document: an explicit tree, a scatter, a paint stroke, or the shared
// templates of a species with variants.
struct WorkPart {
    std::string pointer;     // "/trees/3", "/scatter/1", "/paint/0", "/species/2"
    std::string treePointer; // what bounds its largest tree: the tree or its largest species
    uint64_t trees = 0;      // trees it stands (0 for a species' templates: their trees are counted elsewhere)
    uint64_t grown = 0;      // distinct results it grows
    TreeWork each;           // its largest tree
    uint64_t expandEach = 0; // bytes expanding one of its trees takes (expand.h: its ExpandedTree and spec)
};

struct WorkEstimate {
    uint64_t trees = 0;     // trees the scene stands (excluded ids subtracted; strokes that erase or thin ignored)
    uint64_t grown = 0;     // distinct results growing it builds
    TreeWork perTree;       // the largest tree's bound
    TreeWork allTrees;      // summed over every tree, as `sylva grow` totals them (shared templates counted per tree)
    TreeWork held;          // summed over the distinct results: what render, view and export keep
    uint64_t expandBytes = 0; // what expanding every tree takes (sylva validate does, before growing)
    std::vector<WorkPart> parts;
};

// What a scene may imply: each limit admits every shipped and benchmarked scene with room to spare
// (scenes/README.md, "Limits", lists the shipped scenes' figures).
struct WorkBudget {
    uint64_t trees = 2000000;              // trees in a scene
    uint64_t expandBytes = 2ull << 30;     // expanding them (WorkEstimate::expandBytes)
    uint64_t treeBytes = 2ull << 30;       // one tree, while it grows (TreeWork::peakBytes)
    uint64_t grownBranches = 1000000000;   // branches over the distinct results: the time growing takes
    uint64_t heldBytes = 64ull << 30;      // the distinct results together, for render, view and export
};
inline constexpr WorkBudget kWorkBudget{};

// Which limits apply, each use adding to the one before: expanding the scene (trees and their bytes), growing
// one of its trees (`--tree ID`: also one tree's bytes), growing them all one at a time (sylva validate
// and sylva grow: also the branches grown), or growing them all and keeping every result (render,
// view, export: also the bytes held).
enum class WorkUse { Expand, GrowOne, Stream, Hold };

// The bound for `scene` (one the loader accepted).
WorkEstimate estimateWork(const Scene& scene);

// The limits `use` needs that `estimate` exceeds, one error each, located at the part that contributes
// most (a scatter's count, a tree, a species) and naming the limit; empty when the scene is within budget.
std::vector<LoadError> checkWork(const WorkEstimate& estimate, WorkUse use, const std::string& fileName,
                                 const WorkBudget& budget = kWorkBudget);

// "trees 320 (grown 320), branches <= 1.2 M, triangles <= 30 M, bytes <= 1.4 GiB": `sylva validate
// --verbose`'s estimate line.
std::string describeWork(const WorkEstimate& estimate);

} // namespace scene
