// A sketched tree as render-ready data (docs/sketch-model.md, "Mesh"): each branch's axis becomes a
// skeleton branch, meshed by the same bark mesher as grown trees, and terminal branches get leaf cards.
// Meshes and leaves are kept per branch shape, so after an edit only branches whose shape changed are
// meshed again; the result is byte-identical to a build from nothing.
#pragma once

#include "sketch_tree.h"

#include "growth/bark_mesher.h"
#include "growth/tree_builder.h"

#include <memory>
#include <vector>

namespace sketch {

struct SketchMeshStats {
    size_t branches = 0;  // branches in the skeleton (predicted ones included)
    size_t remeshed = 0;  // branches meshed by this call (the others came from the cache)
};

class SketchMesher {
public:
    // Overwrites `out`: skeleton (one branch per sketch branch, in order; predicted ones too), bark of
    // the ordinary branches and then of the predicted ones (TreeResult::predictedVertices), leaves on terminal ordinary
    // branches when the tree has leaves, and the bounds. `seed` (the tree's) seeds the leaves.
    SketchMeshStats build(const SketchTree& tree, uint64_t seed, const growth::BarkMeshOptions& options,
                          growth::TreeResult& out);

    void clear() { byId_.clear(); }

private:
    struct Chunk {
        std::shared_ptr<const BranchShape> shape; // keeps the key alive
        std::vector<growth::Node> nodes;
        growth::BarkMesh mesh;
        glm::vec3 lo{0}, hi{0};                   // the mesh's bounds
        std::vector<growth::Leaf> leaves;         // valid for leafKey
        uint64_t leafKey = 0;                     // 0: none computed
        uint32_t generation = 0;
    };
    Chunk& chunkFor(const SketchBranch& branch, const growth::BarkMeshOptions& options, SketchMeshStats& stats);

    // By branch id (ids are dense and never reused within a tree): reused while the shape is the same
    // object. Another tree's branch of the same id just replaces the slot.
    std::vector<std::unique_ptr<Chunk>> byId_;
    growth::BarkMesher mesher_;
    growth::Skeleton one_;
    std::vector<growth::Leaf> placed_; // the tree's leaves before packing
    uint32_t generation_ = 0;
};

// The nodes a branch's axis gives: float positions, radii, arcs and a parallel-transported normal,
// consecutive duplicate points dropped.
std::vector<growth::Node> branchNodes(const BranchShape& shape);

} // namespace sketch
