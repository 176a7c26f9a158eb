// glTF 2.0 export of grown trees and forests (tinygltf 2.7), built in memory and written atomically.
//
// Layout of a file:
// - one buffer; one bufferView per attribute, index list, instancing attribute and PNG image;
// - each distinct grown tree (template) once, as two meshes: "<name> bark" (POSITION, NORMAL,
//   TEXCOORD_0, 32-bit indices, material "bark (<species>)") and "<name> leaves" (a quad per leaf:
//   POSITION, NORMAL, TEXCOORD_0, COLOR_0 = the leaf's colour, double-sided alpha-masked "leaves");
//   an empty part (no bark, no leaves, or leaves off) has no mesh;
// - a tree used once, or every tree with instancing off: a node "tree <id> (<species>)" with the
//   tree's translation, rotation about +Y and uniform scale, and children "bark" and "leaves" that
//   reference the template's meshes;
// - a template used by two or more trees with instancing on: a node "<name> (<n> trees)" (extras:
//   "trees", the ids in order) whose children "bark" and "leaves" carry EXT_mesh_gpu_instancing with
//   TRANSLATION (float3), ROTATION (unit float4 quaternion) and SCALE (float3) accessors shared by both;
// - optionally a node "terrain" with the terrain grid (material "terrain").
// Per look (engine/tree_look.h) a bark texture with its normal map (normalTexture) and a leaf texture
// with the look's outline; leaves carry the season's colours in COLOR_0 and shed leaves are left out.
// Textures (engine::makeLeafTexture / makeBarkTexture / makeBarkNormalMap) are PNG bytes in bufferViews with a mimeType,
// never data URIs. A .gltf file embeds its one buffer as a base64 data URI (a single self-contained file).
#pragma once

#include "grown/grown_scene.h"
#include "grown/terrain_mesh.h"

#include "growth/scene/atomic_file.h"
#include "growth/scene/expand.h"
#include "growth/scene/scene.h"
#include "growth/tree_builder.h"

#include "engine/tree_look.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace sylva {

// A grown tree written once and referenced by every tree placed with it.
struct ExportTemplate {
    const growth::TreeResult* tree = nullptr; // not owned; must outlive buildGltf()
    std::string name;                         // "tree 105 (broadleaf)" or "broadleaf variant 3"
    std::string species;                      // names the bark material; empty for a volumes-only tree
    glm::vec3 barkColor = {0.30f, 0.24f, 0.18f}; // linear RGB, [0, 1]
    engine::TreeLook look = engine::TreeLook::Broadleaf; // its bark and leaf textures, autumn colour
};

// A tree placed in the world.
struct ExportPlacement {
    uint32_t id = 0;
    std::string species;
    size_t templateIndex = 0;   // into ExportInput::templates
    glm::dvec3 position{0};     // world metres
    float rotation = 0;         // radians about +Y (right-handed)
    float scale = 1;            // uniform, > 0
};

struct ExportInput {
    std::vector<ExportTemplate> templates;
    std::vector<ExportPlacement> trees;  // in output order (by id)
    const TerrainMesh* terrain = nullptr; // not owned; null: no terrain node
    float season = 1;                     // engine::seasonState(): leaves' colours and shedding as drawn
};

enum class GltfFormat : uint8_t { Binary, Text }; // .glb or .gltf

struct ExportOptions {
    GltfFormat format = GltfFormat::Binary;
    bool leaves = true;     // false: bark only, no leaf meshes, material or texture
    bool instancing = true; // false: one plain node per tree, even where a template repeats
    int textureSize = 256;  // leaf and bark texture size in pixels, [16, 4096]
    std::string generator = "Sylva";
    // Called on the calling thread after each template's meshes and each placed tree (or instanced
    // group's trees) are added: done in [1, total], total = templates + trees.
    std::function<void(size_t done, size_t total)> progress;
};

struct ExportStats {
    size_t meshes = 0;       // glTF meshes (each template's bark and leaves, the terrain)
    size_t nodes = 0;        // glTF nodes
    size_t trees = 0;        // trees placed (instances included)
    size_t instancedGroups = 0; // nodes groups using EXT_mesh_gpu_instancing
    size_t vertices = 0;     // vertices stored in the file: every mesh once, terrain included
    size_t triangles = 0;    // triangles stored in the file: every mesh once, terrain included
    size_t sceneTriangles = 0; // triangles drawn: each tree's template counted once per tree, terrain included
};

struct ExportResult {
    bool ok = false;
    std::string error;         // when !ok: why (no trees, a file too large for GLB, ...)
    std::vector<uint8_t> bytes; // the whole .glb or .gltf file
    ExportStats stats;
};

// Builds the file in memory; a tree whose template has no mesh gets no node (it would be an empty one).
// Fails (ok false, bytes empty) when there are no trees, a template has a null tree, an index is out of
// range, or a GLB would exceed 4 GiB. Thread-safe for separate inputs.
ExportResult buildGltf(const ExportInput& input, const ExportOptions& options);

// A leaf card's four corners in tree-local metres, counter-clockwise seen from +Z (stalk-left,
// stalk-right, tip-right, tip-left: card (x, y) = (-s/2, 0), (s/2, 0), (s/2, s), (-s/2, s)), its
// unit normal (the card's +Z) and the corners' uv (u = x / s + 0.5, v = 1 - y / s).
struct LeafCard {
    glm::vec3 corners[4];
    glm::vec3 normal;
};
LeafCard leafCard(const growth::Leaf& leaf);
inline constexpr float kLeafCardUv[4][2] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};

// The export input for a grown scene: one template per grown result (named after its species
// variant, or after its tree when it has one tree), every tree placed but those deleted in the window
// (scale 0); names, species and bark colours from grown.scene. The pointers refer into `grown` and
// `terrain` (may be null), which must outlive it.
ExportInput makeExportInput(const GrownScene& grown, const TerrainMesh* terrain);

// Writes `bytes` to `path` with scene::writeFileAtomic: all of it or nothing, never a partial file.
// Its destination rules apply: a destination that exists and is not a regular file (a folder, /dev/full)
// or is read-only is refused without touching it; a symbolic link is written through.
scene::WriteResult writeExportFile(const std::filesystem::path& path, std::span<const uint8_t> bytes,
                                   const scene::AtomicWriteOptions& options = {});

} // namespace sylva
