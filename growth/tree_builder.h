// One tree from spec to render-ready data: grow the skeleton, mesh its bark, place its leaves.
//
// A TreeBuilder keeps its working buffers between trees (first touches of fresh memory dominate
// otherwise); use one per thread. TreeResult buffers are reused too when a result is rebuilt.
#pragma once

#include "bark_mesher.h"
#include "grower.h"
#include "leaves.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace growth {

struct TreeResult {
    Skeleton skeleton;
    BarkMesh bark;
    std::vector<LeafInstance> leaves;
    glm::vec3 boundsMin = {0, 0, 0}; // tree-local axis-aligned bounds of bark and leaf cards
    glm::vec3 boundsMax = {0, 0, 0};
};

struct TreeStats {
    size_t branches = 0;   // branches with at least one internode
    size_t internodes = 0;
    size_t leaves = 0;
    size_t vertices = 0;
    size_t triangles = 0;  // bark triangles plus two per leaf card
    bool budgetReached = false;
};

TreeStats statsOf(const TreeResult& result);

struct BuildOptions {
    int maxSteps = -1; // stop growth after this many steps (negative: grow to the end)
    BarkMeshOptions mesh;
};

class TreeBuilder {
public:
    // Requires validateSpec(spec) == nullptr. Overwrites `out`, reusing its buffers.
    void build(const TreeSpec& spec, TreeResult& out, const BuildOptions& options = {});

    // The phases alone, for benchmarks: grow() leaves the skeleton in grower().
    TreeGrower& grower() { return grower_; }
    BarkMesher& mesher() { return mesher_; }

private:
    TreeGrower grower_;
    BarkMesher mesher_;
};

} // namespace growth
