// The plain data the renderer draws: tree meshes (bark and leaf cards, tree-local), tree instances,
// the terrain, overlay lines, the camera and the light. Nothing here knows how trees are grown.
#pragma once

#include "tree_look.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <span>
#include <vector>

namespace engine {

// 24 bytes: position, snorm8 normal (w unused), uv. The terrain's vertex.
struct MeshVertex {
    glm::vec3 position;
    int8_t normal[4];
    float uv[2];
};
static_assert(sizeof(MeshVertex) == 24);

// The box a tree mesh's positions are quantized in: origin + q / 65535 * extent.
struct VertexBox {
    glm::vec3 origin{0};
    glm::vec3 extent{0};
};

// 16 bytes: a tree mesh's bark vertex (and a ground-cover stem's), compact. The position is unorm16 in
// the mesh's VertexBox, its w 0, or kSuggestionVertex for a suggestion (drawn light blue: a sketched
// tree's predicted branches); the unit normal is octahedral in two snorm16 (unfolded to [-1, 1]^2); uv
// are half floats. Decoded by shaders/bark.vert.glsl and decodePosition.
struct TreeVertex {
    uint16_t position[4];
    int16_t normal[2];
    uint16_t uv[2];
};
static_assert(sizeof(TreeVertex) == 16);
constexpr uint16_t kSuggestionVertex = 65535;

inline glm::vec3 decodePosition(const TreeVertex& v, const VertexBox& box)
{
    return box.origin + glm::vec3(float(v.position[0]), float(v.position[1]), float(v.position[2])) * (box.extent / 65535.0f);
}

// 16 bytes: one leaf card, compact. Its frame: +Y from the stalk to the tip, +Z the blade's normal;
// the card spans x in [-size/2, size/2], y in [0, size]. Decoded by shaders/leaf_card.glsl.
struct LeafCard {
    uint16_t position[3]; // the stalk's point, unorm16 in the mesh's leaf box (TreeMeshDesc::leafBox)
    uint16_t size;        // half float, metres
    uint32_t orientation; // unit quaternion (x, y, z, w), "smallest three": the largest component's
                          // index in bits 30-31 (it is positive), the others in 10 bits each from bit
                          // 20 down, in index order, mapped from [-1/sqrt(2), 1/sqrt(2)]
    uint32_t color;       // RGBA8, R in the low byte
};
static_assert(sizeof(LeafCard) == 16);

// The words leafHash() takes.
inline LeafWords leafWords(const LeafCard& c)
{
    LeafWords w;
    std::memcpy(w.data(), &c, sizeof(w));
    return w;
}

// A drawn leaf blade: its half-width at this many stations from the stalk to the tip (station i at
// (i + 0.5) / kLeafBladeStations of the blade, which spans the card from 0.12 to 0.97 of its height),
// in units of the card's size, each in [0, 0.37] (shaders/leaf_blade.glsl).
constexpr size_t kLeafBladeStations = 16;

// One tree shape, drawn by any number of instances. Spans are read during the call that takes them.
struct TreeMeshDesc {
    std::span<const TreeVertex> vertices;
    VertexBox vertexBox;               // the vertices' positions' box
    std::span<const uint32_t> indices; // triangle list into `vertices`
    std::span<const LeafCard> leaves;
    VertexBox leafBox;                 // the leaves' positions' box
    std::span<const float> leafBlade;  // empty: the procedural blade; else kLeafBladeStations half-widths
    glm::vec3 boundsMin{0}, boundsMax{0}; // tree-local
    TreeLook look = TreeLook::Broadleaf;  // its bark and leaf, autumn colour, evergreen (tree_look.h)
    // Or, when set, an implied triangle list (a grown tree's tube grids) instead of `indices`:
    // writeIndices(out) writes impliedIndexCount indices to out. The renderer writes them straight into
    // its index arena and into scratch for the simplifier, so no caller holds a list of its own.
    std::function<void(uint32_t*)> writeIndices{};
    size_t impliedIndexCount = 0;
    // And, when set, its coarser levels implied too (a grown tree's tube grids): writeLevel(error, out)
    // writes the triangle list within `error` (a fraction of the mesh's largest extent) into out, which
    // the renderer takes instead of simplifying (lod.h).
    std::function<void(float, std::vector<uint32_t>&)> writeLevel{};

    size_t indexCount() const { return writeIndices ? impliedIndexCount : indices.size(); }
    // The triangle list: `indices`, or the implied one written into `scratch`.
    std::span<const uint32_t> triangleList(std::vector<uint32_t>& scratch) const
    {
        if (!writeIndices)
            return indices;
        scratch.resize(impliedIndexCount);
        writeIndices(scratch.data());
        return scratch;
    }
};

struct TreeInstanceDesc {
    uint32_t mesh = 0;                    // index into the meshes given to setTreeMeshes
    glm::vec3 position{0};                // world position of the tree's base
    float scale = 1;
    glm::vec4 rotation{0, 0, 0, 1};       // unit quaternion (x, y, z, w)
    glm::vec3 barkColor{0.35f, 0.28f, 0.22f};
    bool highlighted = false;             // drawn with the selection tint
};

// A ground-cover shape (a grass tuft, a shrub): a mesh like a tree's, drawn by ground-cover instances
// (TreeInstanceDesc, their `mesh` an index into the ground-cover meshes). Never a tree: not in the
// trees' mesh or instance indices, not highlighted.
struct GroundCoverMeshDesc {
    TreeMeshDesc mesh;
    bool castsShadows = false; // into the sun's shadow map (a shrub); grass only receives them
};

struct TerrainDesc {
    std::span<const MeshVertex> vertices;
    std::span<const uint32_t> indices;
};

struct LineVertex {
    glm::vec3 position;
    uint32_t color; // RGBA8
};
static_assert(sizeof(LineVertex) == 16);

struct Camera {
    glm::vec3 position{0, 2, -10};
    glm::vec3 forward{0, 0, 1}; // unit
    glm::vec3 up{0, 1, 0};
    float fovY = 0.8727f;       // radians (50 degrees)
    float nearPlane = 0.1f;
    float farPlane = 3000.0f;
};

enum class LeafMode : uint32_t { Axis = 0, Facing = 1, Card = 2 };

// Wind (shaders/wind.glsl): strength 0 draws exactly as no wind.
struct WindDesc {
    float strength = 0;             // 0 still, 1 a fresh breeze, 3 a gale
    glm::vec2 direction{0, 1};      // (x, z) the wind blows toward; normalized by the renderer
    float gusts = 0.5f;             // share of the strength in gusts, [0, 1]
    float gustSpeed = 6;            // m/s, downwind
    float gustLength = 40;          // metres between gust fronts
    bool operator==(const WindDesc&) const = default;
};

struct Lighting {
    glm::vec3 sunDirection{0.4f, 0.8f, 0.3f}; // toward the sun; normalized by the renderer
    glm::vec3 sunColor{2.1f, 1.95f, 1.75f};
    glm::vec3 skyHorizon{0.72f, 0.80f, 0.88f};
    glm::vec3 skyZenith{0.30f, 0.48f, 0.78f};
    float fogDensity = 0.004f;                // per metre
    bool shadows = true;
    LeafMode leafMode = LeafMode::Axis;
    WindDesc wind;
    // The Preetham sky (shaders/sky_model.glsl) instead of the horizon-to-zenith gradient; skyLighting()
    // (sky_model.h) sets the sun's colour and the gradient's ends to match it.
    bool skyModel = false;
    float turbidity = 3;
};

struct FrameStats {
    uint32_t drawCalls = 0;   // vkCmdDraw* calls, an indirect draw counting once
    uint64_t triangles = 0;   // submitted in the main pass
    bool shadowRendered = false;
};

} // namespace engine
