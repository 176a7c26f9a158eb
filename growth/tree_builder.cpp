#include "tree_builder.h"

#include "branch_form.h"
#include "sketch/grow_in.h"
#include "sketch/sketch_mesh.h"

#include <glm/common.hpp>

#include <cassert>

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
        const sketch::GrowIn growIn{options.sketchGrowFrom, options.sketchGrowFraction};
        sketchMesher_->build(growIn.active() ? sketch::grownIn(*spec.sketch, growIn) : *spec.sketch, spec.seed,
                             options.mesh, out); // sets the bounds too
        if (!spec.seeds.empty())
            addGrown(spec, out, options);
        return;
    }
    grower_.reset(spec);
    out.skeleton = grower_.grow(options.maxSteps);
    droopBranches(out.skeleton, grower_.spec()); // growth/branch_form.h
    mesher_.mesh(out.skeleton, options.mesh, out.bark);
    out.predictedVertices = out.predictedTubes = 0;
    out.leafBlade.clear();
    placeLeaves(out.skeleton, grower_.spec(), placed_);
    out.leafBox = packLeaves(placed_, out.leaves);
    setBounds(out);
}

void TreeBuilder::addGrown(const TreeSpec& spec, TreeResult& out, const BuildOptions& options)
{
    // docs/sketch-model.md, "Growth volumes on a sketched tree". The grower's first branches are the
    // seed branches, one per sketch branch in the sketch's order, as the sketch mesher's skeleton is.
    const size_t seeds = spec.seeds.size();
    assert(seeds == out.skeleton.branches.size());
    grower_.reset(spec);
    const Skeleton& g = grower_.grow(options.maxSteps);

    // The grown branches alone for the bark mesher, without parents (their indices count the seed
    // branches; a grown branch gets no collar on a sketched one). Leaves look at children, so they
    // take the whole skeleton.
    grown_.branches.assign(g.branches.begin() + std::ptrdiff_t(seeds), g.branches.end());
    for (Branch& br : grown_.branches)
        br.parent = -1;
    grown_.nodes = g.nodes;
    mesher_.mesh(grown_, options.mesh, grownBark_);
    placeLeaves(g, grower_.spec(), placed_, seeds);
    grownLeafBox_ = packLeaves(placed_, grownLeaves_);

    // Skeleton: the sketch's branches, then the grown ones. Parent indices are the same in both
    // numberings; the grown nodes move to the end of the sketch's.
    Skeleton& sk = out.skeleton;
    const uint32_t seedNodes = g.branches.size() > seeds ? g.branches[seeds].firstNode : uint32_t(g.nodes.size());
    const int64_t shift = int64_t(sk.nodes.size()) - int64_t(seedNodes);
    for (size_t b = 0; b < seeds; ++b)
        sk.branches[b].childCount += g.branches[b].childCount;
    sk.branches.reserve(g.branches.size());
    for (size_t b = seeds; b < g.branches.size(); ++b) {
        Branch br = g.branches[b];
        br.firstNode = uint32_t(int64_t(br.firstNode) + shift);
        sk.branches.push_back(br);
    }
    sk.nodes.insert(sk.nodes.end(), g.nodes.begin() + seedNodes, g.nodes.end());
    sk.steps = g.steps;
    sk.budgetReached = g.budgetReached;

    // Bark: sketched, grown, then the predicted tail (TreeResult::predictedVertices keeps its meaning).
    BarkMesh& bark = out.bark;
    const size_t firstPredictedVertex = bark.vertices.size() - out.predictedVertices;
    const size_t firstPredictedTube = bark.tubes.size() - out.predictedTubes;
    const uint32_t added = uint32_t(grownBark_.vertices.size());
    for (size_t i = firstPredictedTube; i < bark.tubes.size(); ++i)
        bark.tubes[i].firstVertex += added;
    // One box for both, the grown vertices quantized again in it.
    reboxBark(bark, unionBox(bark.box, grownBark_.box));
    reboxBark(grownBark_, bark.box);
    bark.vertices.insert(bark.vertices.begin() + std::ptrdiff_t(firstPredictedVertex), grownBark_.vertices.begin(),
                         grownBark_.vertices.end());
    bark.tubes.insert(bark.tubes.begin() + std::ptrdiff_t(firstPredictedTube), grownBark_.tubes.begin(),
                      grownBark_.tubes.end());
    for (size_t i = 0; i < grownBark_.tubes.size(); ++i)
        bark.tubes[firstPredictedTube + i].firstVertex += uint32_t(firstPredictedVertex);

    // Leaves: the sketch's, then the grown ones, in one box; bounds over everything (as the sketch
    // mesher's own).
    const VertexBox leafBox = out.leaves.empty()     ? grownLeafBox_
                              : grownLeaves_.empty() ? out.leafBox
                                                     : unionBox(out.leafBox, grownLeafBox_);
    reboxLeaves(out.leaves, out.leafBox, leafBox);
    reboxLeaves(grownLeaves_, grownLeafBox_, leafBox);
    out.leafBox = leafBox;
    out.leaves.insert(out.leaves.end(), grownLeaves_.begin(), grownLeaves_.end());
    setBounds(out);
}

void setBounds(TreeResult& out)
{
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    if (!out.bark.vertices.empty()) { // the bark's box is its positions' bounds
        lo = out.bark.box.origin;
        hi = out.bark.box.origin + out.bark.box.extent;
    }
    // A card's far corner is sqrt(0.5^2 + 1) = 1.118 sizes from its stalk.
    for (const LeafInstance& l : out.leaves) {
        const glm::vec3 p = leafPosition(l, out.leafBox), reach(1.1181f * leafSize(l));
        lo = glm::min(lo, p - reach);
        hi = glm::max(hi, p + reach);
    }
    if (lo.x > hi.x)
        lo = hi = out.skeleton.nodes.empty() ? glm::vec3(0) : out.skeleton.nodes[0].position;
    out.boundsMin = lo;
    out.boundsMax = hi;
}

} // namespace growth
