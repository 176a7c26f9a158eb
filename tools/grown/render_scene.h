// The one layer that turns grown trees into the renderer's plain data (docs/architecture.md, "Data flow"): tree
// meshes and instances, the terrain, the light, and cameras from the scene.
#pragma once

#include "grown/grown_scene.h"
#include "grown/ground_cover.h"

#include "engine/render_types.h"
#include "engine/renderer.h"

#include <optional>
#include <string>

namespace sylva {

// A grown tree as the renderer's mesh: spans over `tree`'s own arrays (the layouts are identical), and
// its bark's triangles implied by its tubes (the renderer has growth::writeBarkIndices write them
// where it needs them). `tree` must outlive the desc.
engine::TreeMeshDesc meshDesc(const growth::TreeResult& tree, engine::TreeLook look = engine::TreeLook::Broadleaf);

// The look a tree is drawn with: its species' (scene::Species::look), broadleaf without one.
engine::TreeLook treeLook(const scene::Scene& scene, const scene::ExpandedTree& tree);

// The scene's season for the renderer (scene::Scene::season; summer without one).
float sceneSeason(const scene::Scene& scene);

// Uploads every distinct grown tree as a mesh, every tree as an instance, the scene's understory as
// ground cover (after the trees, never one of them), the terrain and the light.
void uploadScene(const GrownScene& grown, engine::Renderer& renderer);

// The understory placed under the grown trees' crowns, as the renderer's ground cover; drawn from the
// next setTreeMeshes() (uploadScene calls both).
void uploadGroundCover(const GrownScene& grown, engine::Renderer& renderer);

// Ground cover placed again (makeGroundCover(), on a worker) handed to the renderer on the frame thread,
// between frames, without waiting for the GPU or a rebuild (Renderer::updateGroundCover); call
// refreshShadowsAndImpostors() once edits settle, as after tree edits. False, changing nothing, when its
// tuft shapes differ from those uploaded (a layer added, removed or given another kind, width, height
// or colour): the caller then calls uploadGroundCover() and setTreeMeshes() (a rebuild).
bool updateGroundCover(const GroundCover& cover, engine::Renderer& renderer);

// The scene's terrain as the renderer's ground mesh (2 m cells), shaded as forest floor under the grown
// trees' crowns and meadow elsewhere (ground_shade.h); waits for the GPU (setTerrain).
void uploadTerrain(const GrownScene& grown, engine::Renderer& renderer);

// One instance per tree (in grown.trees order), drawing its grown result.
std::vector<engine::TreeInstanceDesc> sceneInstances(const GrownScene& grown);

// The scene's camera called `name` (empty: its first camera, or a view that frames the whole scene
// when it has none). Returns nullopt for an unknown name.
std::optional<engine::Camera> sceneCamera(const GrownScene& grown, const std::string& name);

// The renderer's lighting for the scene (sun toward the scene's light direction).
engine::Lighting sceneLighting(const GrownScene& grown);
// The lighting of the scene's `light` alone: the sun along it, the gradient sky, no wind.
engine::Lighting lightLighting(const scene::Scene& doc);
// The document's wind and sky into `lighting` (no wind: still; no sky: its sun and colours stay).
void applyWindAndSky(const scene::Scene& doc, engine::Lighting& lighting);

} // namespace sylva
