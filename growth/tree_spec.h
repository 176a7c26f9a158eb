// What the grower needs to grow one tree: its volumes (already derived), its seed and its environment.
#pragma once

#include "volume.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace sketch {
struct SketchTree;
}

namespace growth {

struct TreeSpec {
    // Tree-local volumes (the tree's base is the origin). volumes[0] is the root: stacked, parent -1.
    // A stacked volume's parent is the volume it sits on (each volume carries at most one stacked
    // child); an independent volume's parent is the volume whose trunk it grows from. Parents come
    // before children. Stacked volumes must already be aligned (stackOn); validateSpec() checks all this.
    std::vector<Volume> volumes;
    uint64_t seed = 1;                        // the tree's seed: hash64(sceneSeed, treeId)
    glm::vec3 lightDirection = {0, 1, 0};     // unit vector toward the light
    int branchBudget = 20000;                 // at most this many branches; growth stops there
    // A sketched tree (growth/sketch/): built from its drawn branches instead of grown; volumes is then
    // empty.
    std::shared_ptr<const sketch::SketchTree> sketch;
};

// Returns nullptr when the spec is growable, else a static description of the first problem.
const char* validateSpec(const TreeSpec& spec);

} // namespace growth
