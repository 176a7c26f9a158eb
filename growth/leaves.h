// Leaf placement: instances on the outer 70% of terminal branches (docs/growth_model.md, "Leaves").
#pragma once

#include "skeleton.h"
#include "tree_spec.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace growth {

// One leaf card. Its frame: +Y from the stalk to the tip, +Z the blade's normal, +X = Y x Z.
struct LeafInstance {
    glm::vec3 position;    // where the stalk meets the branch, tree-local metres
    float size;            // length of the blade in metres (the card is size x size)
    glm::vec4 orientation; // unit quaternion (x, y, z, w) taking the card frame to tree space
    uint32_t color;        // linear RGBA8, R in the low byte, alpha 255
};
static_assert(sizeof(LeafInstance) == 36);

// Appends the leaves of `skeleton` to `out` (cleared first, capacity kept). A terminal branch (no
// children, level >= 1, at least one internode) gets its volume's leaves.perBranch leaves at
// stratified positions over its outer 70%; each branch draws from its own stream
// hash64(branch seed, 0x1eaf), so leaves never perturb growth.
void placeLeaves(const Skeleton& skeleton, const TreeSpec& spec, std::vector<LeafInstance>& out);

} // namespace growth
