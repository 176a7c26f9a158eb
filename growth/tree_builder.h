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
#include <memory>
#include <vector>

namespace sketch {
class SketchMesher;
}

namespace growth {

struct TreeResult {
    Skeleton skeleton;
    BarkMesh bark;
    // A sketched tree's predicted branches are the last vertices and tubes of `bark`, their positions'
    // w set to kSuggestion (the renderer draws them light blue; export leaves them out). 0 for grown trees.
    uint32_t predictedVertices = 0;
    uint32_t predictedTubes = 0;
    std::vector<LeafInstance> leaves;
    VertexBox leafBox; // the leaves' positions' box (LeafInstance::position)
    // The leaves' drawn blade (a sketched tree's SketchLeaves::blade, as floats: 16 half-widths from
    // stalk to tip in card units); empty for the procedural blade.
    std::vector<float> leafBlade;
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

// Sets the bounds of `result` from its bark and leaf cards.
void setBounds(TreeResult& result);

struct BuildOptions {
    int maxSteps = -1; // stop growth after this many steps (negative: grow to the end)
    // A sketched tree's newest branches part grown (sketch/grow_in.h): the window's animation frames.
    uint32_t sketchGrowFrom = UINT32_MAX;
    float sketchGrowFraction = 1;
    BarkMeshOptions mesh;
};

class TreeBuilder {
public:
    TreeBuilder();
    ~TreeBuilder();
    TreeBuilder(TreeBuilder&&) noexcept;
    TreeBuilder& operator=(TreeBuilder&&) noexcept;

    // Requires validateSpec(spec) == nullptr. Overwrites `out`, reusing its buffers. A sketched tree
    // with volumes (TreeSpec::seeds) gets the sketch's branches first (skeleton, bark and leaves as the
    // sketch mesher makes them) and then those the grower adds in the volumes, with the predicted
    // branches' bark still last.
    void build(const TreeSpec& spec, TreeResult& out, const BuildOptions& options = {});

    // The phases alone, for benchmarks: grow() leaves the skeleton in grower().
    TreeGrower& grower() { return grower_; }
    BarkMesher& mesher() { return mesher_; }

private:
    void addGrown(const TreeSpec& spec, TreeResult& out, const BuildOptions& options);

    TreeGrower grower_;
    BarkMesher mesher_;
    std::unique_ptr<sketch::SketchMesher> sketchMesher_; // made for the first sketched tree
    Skeleton grown_;                                     // a sketched tree's grown branches alone
    BarkMesh grownBark_;
    std::vector<LeafInstance> grownLeaves_;
    VertexBox grownLeafBox_;
    std::vector<Leaf> placed_; // leaves as placed, before packing
};

} // namespace growth
