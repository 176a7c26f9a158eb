// Level-of-detail geometry for tree meshes: simplified bark (meshoptimizer, Kapoulkine's simplifier)
// and a spread order for leaf cards so that any prefix covers the whole crown.
#pragma once

#include "render_types.h"

#include <cstdint>
#include <span>
#include <vector>

namespace engine {

// Bark indices simplified toward `targetFraction` of the triangles, within `targetError` of the
// mesh's extent (meshopt_simplify). The result indexes the same vertices. Deterministic.
std::vector<uint32_t> simplifyBark(std::span<const glm::vec3> positions, std::span<const uint32_t> indices,
                                   float targetFraction, float targetError);

// The renderer's simplified bark, what Renderer::setTreeMeshes computes and Renderer::updateTreeMesh
// expects: `near` within kNearBarkError of the tree's size (a third to a half of the triangles; the
// mesher's rings along smooth branches and around thin ones are what goes), drawn at level 0 instead
// of the full mesh while that error is under two pixels; `reduced` within kReducedBarkError, level 1's.
// A mesh that implies its levels (TreeMeshDesc::writeLevel: a grown tree's tube grids) gets those;
// any other is simplified by meshoptimizer, the reduced level from the near one.
constexpr float kNearBarkError = 0.001f;
constexpr float kReducedBarkError = 0.005f;
struct SimplifiedBark {
    std::vector<uint32_t> near, reduced;
};
SimplifiedBark simplifiedBark(const TreeMeshDesc& mesh);

// The same for a tree regrown during an edit. Implied levels are quick already: simplifiedBark's.
// Otherwise in a fifth of the time (about 1 ms for 20,000 triangles, where meshoptimizer's simplifier
// takes 5): no near level (the renderer draws the full mesh instead, the better one) and the reduced
// level from meshoptimizer's sloppy simplifier, which clusters vertices without keeping topology (a
// fifth more triangles for the same error).
SimplifiedBark quickSimplifiedBark(const TreeMeshDesc& mesh);

// Writes `leaves` into `out` in an order where every prefix is spread over the whole tree (a fixed
// stride permutation), so a level of detail can draw the first n leaves.
void spreadLeaves(std::span<const LeafCard> leaves, LeafCard* out);

// The mean card size of `leaves` (0 for none): how large a tree's leaves are on screen, for thinning.
float meanLeafSize(std::span<const LeafCard> leaves);

} // namespace engine
