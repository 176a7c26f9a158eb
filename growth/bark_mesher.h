// Bark meshing: every branch of a skeleton as a tube of rings (docs/growth_model.md, "Bark mesh").
//
// Rings are oriented by parallel transport along the branch; an internode that turns sharply gets
// extra rings on a Hermite curve through its nodes (ring count by curvature); a branch's side count
// follows its base radius (thin twigs get three sides). Each ring has sides + 1 vertices (the seam is
// duplicated for uv) and a branch ends in a one-vertex cone, so no triangle is degenerate.
// A trunk-only branch with S internodes that turn less than maxTurn and R sides and no flare
// (Skeleton::flare 0) therefore has exactly (S + 1) * (R + 1) + 1 vertices and (S * R * 2 + R) triangles.
// The main trunk's foot flares into buttresses (Skeleton::flare; extra rings over its bottom 0.5-1 m,
// at least 24 sides) and a branch at least 2 cm thick swells into a collar where it leaves its parent
// (two extra rings): docs/growth_model.md, "Pipe model, flare and collars".
//
// Output is built counts -> prefix offsets -> fill, into buffers reused across trees.
#pragma once

#include "skeleton.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace growth {

struct BarkVertex {
    glm::vec3 position; // tree-local metres
    int8_t normal[4];   // unit normal as snorm8 (x, y, z); w = 0 (127: a sketch's predicted branch)
    glm::vec2 uv;       // u around the branch in [0, 1], v along it in base circumferences
};
static_assert(sizeof(BarkVertex) == 24);

struct BarkMesh {
    std::vector<BarkVertex> vertices;
    std::vector<uint32_t> indices; // triangle list, counter-clockwise seen from outside
    size_t triangleCount() const { return indices.size() / 3; }
};

struct BarkMeshOptions {
    float sideLength = 0.03f;   // target edge length around a ring, metres: sides = ceil(2 pi r / this)
    int minSides = 3;           // [3, maxSides]
    int maxSides = 16;          // [minSides, 32]
    float maxTurn = 0.35f;      // radians an internode may turn before it gets another ring
    int maxSubdivisions = 4;    // rings per internode at most
};

class BarkMesher {
public:
    // Meshes every branch with at least one internode. `out` is overwritten; its capacity is kept.
    // Requires computed radii (TreeGrower::grow does that).
    void mesh(const Skeleton& skeleton, const BarkMeshOptions& options, BarkMesh& out);

private:
    struct BranchLayout {
        uint32_t firstVertex;
        uint32_t firstIndex;
        uint16_t sides;
        uint16_t rings;
    };
    std::vector<BranchLayout> layout_;
    std::vector<glm::vec3> tangents_;   // per node
    std::vector<uint8_t> subdivisions_; // per node: rings of the internode starting there
};

} // namespace growth
