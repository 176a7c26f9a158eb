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
// Output is built counts -> prefix offsets -> fill, into buffers reused across trees. The triangles
// are implied by the tubes' grids (BarkTube): the mesher writes vertices only.
#pragma once

#include "skeleton.h"
#include "vertex_codec.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace growth {

// 16 bytes (vertex_codec.h): the position as unorm16 in the mesh's box (BarkMesh::box), [3] 0 or
// kSuggestion (a sketch's predicted branch); the unit normal octahedral in two snorm16; uv as half
// floats, u around the branch in [0, 1], v along it in base circumferences.
struct BarkVertex {
    BarkVertex() noexcept {} // left uninitialized: the mesher writes every field (resize must not zero)
    uint16_t position[4];
    int16_t normal[2];
    uint16_t uv[2];
};
static_assert(sizeof(BarkVertex) == 16);
inline constexpr uint16_t kSuggestion = 65535;

// One branch's tube: `rings` rings of sides + 1 vertices from firstVertex (the seam doubled for uv),
// then one tip vertex. Its triangles are implied by that grid (two a side between consecutive rings,
// one a side from the last ring to the tip), so a mesh keeps no index buffer: writeBarkIndices writes
// them where they are needed (an upload arena, an export, a simplifier).
struct BarkTube {
    uint32_t firstVertex;
    uint16_t sides; // >= 3
    uint16_t rings; // >= 2
    uint32_t triangleCount() const { return uint32_t(sides) * (2u * (uint32_t(rings) - 1u) + 1u); }
    uint32_t vertexCount() const { return uint32_t(rings) * (uint32_t(sides) + 1u) + 1u; }
};
static_assert(sizeof(BarkTube) == 8);

struct BarkMesh {
    std::vector<BarkVertex> vertices;
    std::vector<BarkTube> tubes; // in branch order; the tubes' vertex ranges follow each other
    VertexBox box;               // the positions' box: their exact bounds when meshed
    size_t triangleCount() const;
    size_t indexCount() const { return 3 * triangleCount(); }
    glm::vec3 position(size_t i) const { return decodePosition(vertices[i].position, box); }
    glm::vec3 normal(size_t i) const { return decodeNormal(vertices[i].normal); }
    glm::vec2 uv(size_t i) const { return decodeUv(vertices[i].uv); }
};

// Appends `from`'s vertices and tubes to `to`, its positions quantized again in to.box (which must
// hold them: a second rounding, so at most a step from the float they began as).
void appendBark(BarkMesh& to, const BarkMesh& from);
// Quantizes `mesh`'s positions in `box` instead (which must hold them).
void reboxBark(BarkMesh& mesh, const VertexBox& box);
// The smallest box holding both.
VertexBox unionBox(const VertexBox& a, const VertexBox& b);

// Writes the triangle list of `tubes` (counter-clockwise seen from outside) to out: 3 *
// triangleCount indices, in tube order.
void writeBarkIndices(std::span<const BarkTube> tubes, uint32_t* out);
// The whole mesh's triangle list, into `out` (resized; its capacity is kept).
void barkIndices(const BarkMesh& mesh, std::vector<uint32_t>& out);
std::vector<uint32_t> barkIndices(const BarkMesh& mesh);
size_t triangleCount(std::span<const BarkTube> tubes);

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
    // The last mesh's positions before quantization (tests measure the format's error with them).
    const std::vector<glm::vec3>& floatPositions() const { return positions_; }

private:
    struct BranchLayout {
        uint32_t firstVertex;
        uint16_t sides;
        uint16_t rings;
    };
    std::vector<BranchLayout> layout_;
    std::vector<glm::vec3> tangents_;   // per node
    std::vector<glm::vec3> positions_;  // per vertex, before quantization
    std::vector<uint8_t> subdivisions_; // per node: rings of the internode starting there
};

} // namespace growth
