// What the grower needs to grow one tree: its volumes (already derived), its seed and its environment.
#pragma once

#include "skeleton.h"
#include "volume.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace sketch {
struct SketchTree;
}

namespace growth {

// A branch the grower starts with instead of growing it (docs/sketch-model.md, "Growth volumes on a
// sketched tree"): one per branch of a sketched tree, in the sketch's order. It never grows; a host (a
// branch with a volume) plans and sprouts children with that volume's parameters as a grown branch of
// its level would.
struct SeedBranch {
    std::vector<Node> nodes; // its axis (positions, parallel-transported normals, arcs, radii): >= 1 node, >= 2 for a host
    int parent = -1;         // an earlier seed branch, or -1
    int volume = -1;         // the volume that owns it, or -1: it grows nothing
    uint8_t level = 0;       // depth in the sketch: trunk 0, its children 1, ...
    bool operator==(const SeedBranch&) const = default;
};

struct TreeSpec {
    // Tree-local volumes (the tree's base is the origin). volumes[0] is the root: stacked, parent -1.
    // A stacked volume's parent is the volume it sits on (each volume carries at most one stacked
    // child); an independent volume's parent is the volume whose trunk it grows from. Parents come
    // before children. Stacked volumes must already be aligned (stackOn); validateSpec() checks all this.
    std::vector<Volume> volumes;
    uint64_t seed = 1;                        // the tree's seed: hash64(sceneSeed, treeId)
    glm::vec3 lightDirection = {0, 1, 0};     // unit vector toward the light
    int branchBudget = 20000;                 // at most this many branches; growth stops there
    // A sketched tree (growth/sketch/): built from its drawn branches instead of grown. With volumes
    // too, `seeds` holds its branches (sketch::hostSeeds) and the grower grows their children in the
    // volumes instead of growing trunks (docs/sketch-model.md, "Growth volumes on a sketched tree").
    std::shared_ptr<const sketch::SketchTree> sketch;
    std::vector<SeedBranch> seeds;
};

// Returns nullptr when the spec is growable, else a static description of the first problem.
const char* validateSpec(const TreeSpec& spec);

// True when the two specs grow the same tree: equal volumes, seed, light, budget, seed branches and
// sketch (compared by value, not by pointer). What live regrowth compares to find the trees an edit
// of a species, a brush stroke or the terrain changed.
bool sameSpec(const TreeSpec& a, const TreeSpec& b);

} // namespace growth
