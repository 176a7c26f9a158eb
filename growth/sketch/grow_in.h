// Branches that appear by an edit (a prediction, a propagation) grow in over a fraction of a second
// instead of popping in (one of the thesis users' wishes, Ch. 5; docs/sketch-model.md, "Growing in"):
// the tree as it looks part way, for the window's animation frames. Display only: documents never hold it.
#pragma once

#include "sketch_tree.h"

namespace sketch {

struct GrowIn {
    uint32_t firstId = UINT32_MAX; // branches with this id or above are the new ones
    float fraction = 1;            // how far they have grown, (0, 1]
    bool active() const { return firstId != UINT32_MAX && fraction < 1; }
};

// `tree` with every new subtree (a new branch whose parent is old, with everything below it) scaled
// by `fraction` about its base; the other branches keep their shape objects (and so their cached meshes).
SketchTree grownIn(const SketchTree& tree, const GrowIn& growIn);

} // namespace sketch
