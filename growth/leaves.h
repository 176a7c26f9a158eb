// Leaf placement along the last two branch orders (docs/growth_model.md, "Leaves").
#pragma once

#include "skeleton.h"
#include "tree_spec.h"
#include "vertex_codec.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace growth {

// One leaf card as placed. Its frame: +Y from the stalk to the tip, +Z the blade's normal, +X = Y x Z.
struct Leaf {
    glm::vec3 position;    // where the stalk meets the branch, tree-local metres
    float size;            // length of the blade in metres (the card is size x size)
    glm::vec4 orientation; // unit quaternion (x, y, z, w) taking the card frame to tree space
    uint32_t color;        // linear RGB8, R in the low byte; the high byte is the leaf's own
                           // variation value in [0, 255] (a renderer may tint by it; 255 for leaves
                           // without one), never an opacity
};

// A leaf as a tree keeps it and the renderer draws it: 16 bytes, against a Leaf's 36.
struct LeafInstance {
    uint16_t position[3]; // unorm16 in the tree's leaf box (vertex_codec.h, encodePosition)
    uint16_t size;        // half float, metres
    uint32_t orientation; // encodeQuaternion
    uint32_t color;       // Leaf::color
};
static_assert(sizeof(LeafInstance) == 16);

// Packs `leaves` into `out` (cleared first, capacity kept) in the box of their positions, returned.
VertexBox packLeaves(std::span<const Leaf> leaves, std::vector<LeafInstance>& out);
LeafInstance packLeaf(const Leaf& leaf, const VertexBox& box);
Leaf unpackLeaf(const LeafInstance& leaf, const VertexBox& box);
// Its position and size alone (bounds need no orientation).
inline glm::vec3 leafPosition(const LeafInstance& leaf, const VertexBox& box) { return decodePosition(leaf.position, box); }
inline float leafSize(const LeafInstance& leaf) { return glm::unpackHalf1x16(leaf.size); }
// Quantizes leaves packed in `from` again in `to` (which holds their positions): a merge's one box.
void reboxLeaves(std::span<LeafInstance> leaves, const VertexBox& from, const VertexBox& to);

// Leaves per tree: kLeafGain * leaves.perBranch per terminal branch (see placeLeaves).
inline constexpr float kLeafGain = 1.0f;

// At most this many leaves per branch of a volume, on average over a tree (placeLeaves rounds each
// leafy branch up by at most one leaf node): what the work estimate budgets.
inline constexpr uint64_t leafBoundPerBranch(int perBranch, int perNode)
{
    return uint64_t(kLeafGain * float(perBranch < 0 ? 0 : perBranch)) + 1u + uint64_t(perNode < 1 ? 1 : perNode);
}

// Appends the leaves of `skeleton` to `out` (cleared first, capacity kept), on branches from
// `firstBranch` on (a sketched tree's grown branches follow its seed branches).
//
// Leafy branches are the last two orders: a branch of level >= 1 with at least one internode whose
// children (if any) have no children. Per volume the leaf count is kLeafGain * leaves.perBranch per terminal
// branch, spread evenly over the leafy branches' outer parts (a terminal branch's outer 90%, a
// second-to-last one's outer 70%), from each tip inward. Leaf nodes carry leaves.perNode leaves evenly
// around the branch, each node turned leaves.divergence from the last (phyllotaxis); sizes shrink from
// 1.2 to 0.8 times leaves.size toward the tip; stalks and blades turn toward the light (up and out of
// the crown). Each branch draws from its own stream hash64(branch seed, 0x1eaf), so leaves never
// perturb growth.
void placeLeaves(const Skeleton& skeleton, const TreeSpec& spec, std::vector<Leaf>& out,
                 size_t firstBranch = 0);

} // namespace growth
