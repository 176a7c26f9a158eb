#include "tree_builder.h"

#include "sketch/sketch_mesh.h"

#include <glm/common.hpp>

namespace growth {

TreeStats statsOf(const TreeResult& r)
{
    TreeStats s;
    for (const Branch& b : r.skeleton.branches) {
        if (b.nodeCount >= 2)
            s.branches++;
        s.internodes += b.nodeCount > 0 ? b.nodeCount - 1u : 0u;
    }
    s.leaves = r.leaves.size();
    s.vertices = r.bark.vertices.size() + 4 * r.leaves.size();
    s.triangles = r.bark.triangleCount() + 2 * r.leaves.size();
    s.budgetReached = r.skeleton.budgetReached;
    return s;
}

TreeBuilder::TreeBuilder() = default;
TreeBuilder::~TreeBuilder() = default;
TreeBuilder::TreeBuilder(TreeBuilder&&) noexcept = default;
TreeBuilder& TreeBuilder::operator=(TreeBuilder&&) noexcept = default;

void TreeBuilder::build(const TreeSpec& spec, TreeResult& out, const BuildOptions& options)
{
    if (spec.sketch) {
        if (!sketchMesher_)
            sketchMesher_ = std::make_unique<sketch::SketchMesher>();
        sketchMesher_->build(*spec.sketch, spec.seed, options.mesh, out); // sets the bounds too
        return;
    }
    grower_.reset(spec);
    out.skeleton = grower_.grow(options.maxSteps);
    mesher_.mesh(out.skeleton, options.mesh, out.bark);
    out.predictedVertices = out.predictedIndices = 0;
    placeLeaves(out.skeleton, grower_.spec(), out.leaves);
    setBounds(out);
}

void setBounds(TreeResult& out)
{
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const BarkVertex& v : out.bark.vertices) {
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    // A card's far corner is sqrt(0.5^2 + 1) = 1.118 sizes from its stalk.
    for (const LeafInstance& l : out.leaves) {
        lo = glm::min(lo, l.position - glm::vec3(1.1181f * l.size));
        hi = glm::max(hi, l.position + glm::vec3(1.1181f * l.size));
    }
    if (lo.x > hi.x)
        lo = hi = out.skeleton.nodes.empty() ? glm::vec3(0) : out.skeleton.nodes[0].position;
    out.boundsMin = lo;
    out.boundsMax = hi;
}

} // namespace growth
