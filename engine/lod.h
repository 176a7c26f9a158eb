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
std::vector<uint32_t> simplifyBark(std::span<const MeshVertex> vertices, std::span<const uint32_t> indices,
                                   float targetFraction, float targetError);

// The renderer's level-1 bark: a tenth of the triangles within 2% of the tree's size. What
// Renderer::setTreeMeshes computes and what Renderer::updateTreeMesh expects.
std::vector<uint32_t> levelOneBark(std::span<const MeshVertex> vertices, std::span<const uint32_t> indices);

// Writes `leaves` into `out` in an order where every prefix is spread over the whole tree (a fixed
// stride permutation), so a level of detail can draw the first n leaves.
void spreadLeaves(std::span<const LeafCard> leaves, LeafCard* out);

} // namespace engine
