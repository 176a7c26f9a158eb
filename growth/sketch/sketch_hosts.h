// Growth volumes on a sketched tree (docs/sketch-model.md, "Growth volumes on a sketched tree"): the
// sketch's branches as the grower's seed branches, each owned by the volume its tip lies in.
#pragma once

#include "sketch_tree.h"

#include "growth/tree_spec.h"

#include <vector>

namespace sketch {

// One seed branch per branch of `tree`, in its order: nodes as the mesher makes them (branchNodes), the
// parent's index, the depth (trunk 0). A branch that is not predicted and whose tip (its axis's last
// point) lies inside a volume is a host owned by the last such volume in document order (the grower's
// rule for the owner of a trunk's bud); every other branch has volume -1.
std::vector<growth::SeedBranch> hostSeeds(const SketchTree& tree, const std::vector<growth::Volume>& volumes);

} // namespace sketch
