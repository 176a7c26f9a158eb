#include "sketch_mesh.h"

#include "branch_axis.h"
#include "shape_ratio.h"

#include "growth/frame_math.h"
#include "growth/rng.h"

#include <glm/geometric.hpp>

#include <glm/common.hpp>

#include <cmath>
#include <cstring>

namespace sketch {
namespace {

using growth::BarkMesh;
using growth::Leaf;
using growth::Node;

constexpr uint64_t kLeafStream = 0x1eaf5e7c;
constexpr float kOuterFraction = 0.7f; // leaves on the outer 70% of a terminal branch, as grown trees
constexpr float kTwoPi = 6.28318530717959f;

uint64_t leafKey(const SketchLeaves& l, uint64_t seed, uint32_t id)
{
    uint64_t h = growth::hash64(seed, id);
    const double values[] = {l.color.x, l.color.y, l.color.z, l.size, double(l.perBranch)};
    for (double v : values) {
        uint64_t bits;
        std::memcpy(&bits, &v, 8);
        h = growth::hash64(h, bits);
    }
    return h | 1u;
}

// Leaf cards along a terminal branch: stratified over its outer 70%, stalks 0.8 rad off the branch
// toward a random side, blades facing up (as grown trees' leaves), a little size and colour jitter.
void branchLeaves(const std::vector<Node>& n, const SketchLeaves& params, uint64_t seed, std::vector<Leaf>& out)
{
    out.clear();
    if (n.size() < 2 || params.perBranch <= 0)
        return;
    growth::Pcg32 rng(seed);
    const float total = n.back().arc;
    const glm::vec3 color(float(params.color.x), float(params.color.y), float(params.color.z));
    size_t j = 0;
    for (int i = 0; i < params.perBranch; ++i) {
        float u = rng.uniform(), azimuth = rng.uniform(0.0f, kTwoPi), scale = rng.uniform(0.8f, 1.2f);
        float shade = 1.0f + 0.15f * rng.uniform(-1.0f, 1.0f);
        float arc = total * (1.0f - kOuterFraction + kOuterFraction * (float(i) + u) / float(params.perBranch));
        while (j + 2 < n.size() && n[j + 1].arc < arc)
            ++j;
        glm::vec3 tangent = glm::normalize(n[j + 1].position - n[j].position);
        glm::vec3 e1 = growth::detail::perpendicular(tangent), e2 = glm::cross(tangent, e1);
        float span = n[j + 1].arc - n[j].arc;
        float t = span > 0 ? std::fmin(std::fmax((arc - n[j].arc) / span, 0.0f), 1.0f) : 0.0f;
        glm::vec3 side = std::cos(azimuth) * e1 + std::sin(azimuth) * e2;
        glm::vec3 y = 0.6967067f * tangent + 0.7173561f * side;
        glm::vec3 zGuess = glm::vec3(0, 1, 0) - y.y * y;
        float zl = glm::length(zGuess);
        glm::vec3 z = zl > 1e-4f ? zGuess / zl : growth::detail::perpendicular(y);
        Leaf leaf;
        leaf.position = n[j].position + t * (n[j + 1].position - n[j].position);
        leaf.size = float(params.size) * scale;
        leaf.orientation = growth::detail::quatFromBasis(glm::cross(y, z), y, z);
        leaf.color = growth::detail::packColor(color * shade);
        out.push_back(leaf);
    }
}

} // namespace

std::vector<Node> branchNodes(const BranchShape& shape)
{
    Axis axis = axisOf(shape.outline);
    std::vector<Node> nodes;
    for (size_t i = 0; i < axis.points.size(); ++i) {
        glm::vec3 p(axis.points[i]);
        if (!nodes.empty() && glm::length(p - nodes.back().position) < 1e-5f)
            continue;
        Node n;
        n.position = p;
        n.radius = std::fmax(float(axis.radius[i]), 1e-4f);
        n.arc = nodes.empty() ? 0.0f : nodes.back().arc + glm::length(p - nodes.back().position);
        n.normal = glm::vec3(0);
        nodes.push_back(n);
    }
    for (size_t i = 0; i + 1 < nodes.size(); ++i) {
        glm::vec3 tangent = glm::normalize(nodes[i + 1].position - nodes[i].position);
        nodes[i].normal = i == 0 ? growth::detail::perpendicular(tangent) : growth::detail::transport(nodes[i - 1].normal, tangent);
    }
    if (nodes.size() >= 2)
        nodes.back().normal = nodes[nodes.size() - 2].normal;
    return nodes;
}

SketchMesher::Chunk& SketchMesher::chunkFor(const SketchBranch& b, const growth::BarkMeshOptions& options,
                                            SketchMeshStats& stats)
{
    if (b.id >= byId_.size())
        byId_.resize(size_t(b.id) + 1);
    std::unique_ptr<Chunk>& slot = byId_[b.id];
    if (!slot)
        slot = std::make_unique<Chunk>();
    Chunk& c = *slot;
    c.generation = generation_;
    if (c.shape == b.shape)
        return c;
    c.shape = b.shape;
    c.leafKey = 0;
    c.nodes = branchNodes(*b.shape);
    one_.branches.assign(1, growth::Branch{});
    one_.nodes = c.nodes;
    growth::Branch& br = one_.branches[0];
    br.nodeCount = br.maxNodes = uint16_t(c.nodes.size());
    br.growing = false;
    mesher_.mesh(one_, options, c.mesh);
    c.lo = c.mesh.vertices.empty() ? glm::vec3(INFINITY) : c.mesh.box.origin;
    c.hi = c.mesh.vertices.empty() ? glm::vec3(-INFINITY) : c.mesh.box.origin + c.mesh.box.extent;
    stats.remeshed++;
    return c;
}

SketchMeshStats SketchMesher::build(const SketchTree& tree, uint64_t seed, const growth::BarkMeshOptions& options,
                                    growth::TreeResult& out)
{
    SketchMeshStats stats;
    ++generation_;
    const size_t n = tree.branches.size();
    // First the chunks and the sizes, so the output buffers (kept from the last build: fresh memory
    // would cost a page fault every 4 KB) are filled without growing.
    std::vector<Chunk*> chunks(n);
    std::vector<uint32_t> ordinaryChildren(n, 0);
    std::vector<int> parentOf(n, -1);
    const std::vector<int> index = indexById(tree);
    size_t nodes = 0, vertices = 0, tubes = 0;
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (size_t i = 0; i < n; ++i) {
        const SketchBranch& b = tree.branches[i];
        parentOf[i] = b.parent < index.size() ? index[b.parent] : -1;
        if (parentOf[i] >= 0 && b.kind != BranchKind::Predicted)
            ordinaryChildren[size_t(parentOf[i])]++;
        chunks[i] = &chunkFor(b, options, stats);
        lo = glm::min(lo, chunks[i]->lo);
        hi = glm::max(hi, chunks[i]->hi);
        nodes += chunks[i]->nodes.size();
        vertices += chunks[i]->mesh.vertices.size();
        tubes += chunks[i]->mesh.tubes.size();
    }
    growth::Skeleton& sk = out.skeleton;
    sk.branches.clear();
    sk.nodes.clear();
    sk.steps = 0;
    sk.budgetReached = false;
    sk.branches.reserve(n);
    sk.nodes.reserve(nodes);
    out.bark.vertices.clear();
    out.bark.tubes.clear();
    out.bark.vertices.reserve(vertices);
    out.bark.tubes.reserve(tubes);
    out.bark.box = {};
    for (size_t i = 0; i < n; ++i)
        out.bark.box = unionBox(out.bark.box, chunks[i]->mesh.box); // every chunk's vertices, quantized again in it
    placed_.clear();
    out.leafBlade.clear();
    if (tree.leaves)
        out.leafBlade.assign(tree.leaves->blade.begin(), tree.leaves->blade.end());
    std::vector<const Chunk*> predicted;
    for (size_t i = 0; i < n; ++i) {
        const SketchBranch& b = tree.branches[i];
        Chunk& c = *chunks[i];
        growth::Branch br;
        br.parent = parentOf[i];
        br.trunk = br.parent < 0;
        br.level = br.order = br.parent < 0 ? 0 : uint8_t(std::min(255, sk.branches[size_t(br.parent)].level + 1));
        br.growing = false;
        br.firstNode = uint32_t(sk.nodes.size());
        br.nodeCount = br.maxNodes = uint16_t(c.nodes.size());
        br.childCount = ordinaryChildren[i];
        br.length = c.nodes.empty() ? 0.0f : c.nodes.back().arc;
        br.attachArc = br.parent < 0 ? 0.0f : float(b.position) * sk.branches[size_t(br.parent)].length;
        br.seed = growth::hash64(seed, b.id);
        sk.branches.push_back(br);
        sk.nodes.insert(sk.nodes.end(), c.nodes.begin(), c.nodes.end());
        if (b.kind == BranchKind::Predicted)
            predicted.push_back(&c);
        else
            appendBark(out.bark, c.mesh);
        if (b.kind == BranchKind::Predicted || ordinaryChildren[i] != 0 || br.parent < 0 || !tree.leaves)
            continue;
        uint64_t key = leafKey(*tree.leaves, seed, b.id);
        if (c.leafKey != key) {
            branchLeaves(c.nodes, *tree.leaves, growth::hash64(br.seed, kLeafStream), c.leaves);
            c.leafKey = key;
        }
        placed_.insert(placed_.end(), c.leaves.begin(), c.leaves.end());
    }
    // Predictions last, flagged in the position's w (growth::kSuggestion).
    const size_t firstVertex = out.bark.vertices.size(), firstTube = out.bark.tubes.size();
    for (const Chunk* c : predicted)
        appendBark(out.bark, c->mesh);
    for (size_t v = firstVertex; v < out.bark.vertices.size(); ++v)
        out.bark.vertices[v].position[3] = growth::kSuggestion;
    out.predictedVertices = uint32_t(out.bark.vertices.size() - firstVertex);
    out.predictedTubes = uint32_t(out.bark.tubes.size() - firstTube);
    sk.trunkBaseRadius = sk.nodes.empty() ? 0.0f : sk.nodes[0].radius;
    // Bounds from the chunks' and the leaf cards' (a card's far corner is 1.118 sizes from its stalk).
    for (const Leaf& l : placed_) {
        lo = glm::min(lo, l.position - glm::vec3(1.1181f * l.size));
        hi = glm::max(hi, l.position + glm::vec3(1.1181f * l.size));
    }
    out.leafBox = growth::packLeaves(placed_, out.leaves);
    if (lo.x > hi.x)
        lo = hi = glm::vec3(0);
    out.boundsMin = lo;
    out.boundsMax = hi;
    // Branches that are gone leave the cache.
    for (std::unique_ptr<Chunk>& slot : byId_)
        if (slot && slot->generation != generation_)
            slot.reset();
    stats.branches = tree.branches.size();
    return stats;
}

} // namespace sketch
