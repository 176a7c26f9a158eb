// A grown tree's skeleton: branches as polylines of nodes, the output of the grower and the input of
// meshing, leaf placement, picking and export.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace growth {

struct Node {
    glm::vec3 position; // tree-local metres
    glm::vec3 normal;   // parallel-transported unit vector perpendicular to the branch at this node
    float arc;          // distance along the branch from its first node, metres
    float radius;       // bark radius in metres (pipe model); 0 until computeRadii() ran
    bool operator==(const Node&) const = default;
};

struct Branch {
    int parent = -1;        // parent branch, -1 for the main trunk
    int volume = 0;         // owning volume (trunks: the stack volume they started in)
    uint8_t order = 0;      // absolute order: main trunk 0, its children 1, an independent sub-trunk 1
    uint8_t level = 0;      // depth below its own trunk: trunks 0 (counts, segments, lengths use this)
    bool trunk = false;     // the main trunk or an independent volume's sub-trunk
    bool growing = true;    // false once the branch reached its length, left its volume or was cut off
    uint32_t firstNode = 0; // index of its first node in Skeleton::nodes
    uint16_t nodeCount = 0; // nodes grown so far, >= 1 (the attach point)
    uint16_t maxNodes = 0;  // segments + 1: the slots reserved in Skeleton::nodes
    uint32_t childCount = 0;// children that have sprouted
    float length = 0;       // target length L, metres
    float internode = 0;    // l = L / segments, metres
    float attachArc = 0;    // distance along the parent from its first node to the attach point
    uint32_t attachNode = 0;// the parent's node (local index) at the start of the attach internode
    uint64_t seed = 0;      // this branch's seed: hash64(parent seed, child index)
};

struct Skeleton {
    std::vector<Branch> branches; // in creation order: a parent always precedes its children
    std::vector<Node> nodes;      // branch b owns nodes[b.firstNode, b.firstNode + b.maxNodes)
    int steps = 0;                // growth steps taken
    bool budgetReached = false;   // the branch budget stopped growth
    float trunkBaseRadius = 0;    // the main trunk's radius at its base (growth/pipe_model.h)
    float flare = 0;              // root flare of the main trunk, a fraction of its base radius (bark mesher)

    // Nodes of branch b that exist so far.
    const Node* begin(const Branch& b) const { return nodes.data() + b.firstNode; }
    const Node* end(const Branch& b) const { return nodes.data() + b.firstNode + b.nodeCount; }
};

// Branches whose grown nodes form a segment, i.e. have at least two nodes.
inline bool hasSegment(const Branch& b) { return b.nodeCount >= 2; }

} // namespace growth
