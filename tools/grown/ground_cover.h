// The scene's understory as the renderer's ground cover (Renderer::setGroundCover): the canopy the
// grown trees cast, the tufts placed under it (growth/scene/understory.h), a few tuft shapes per layer
// and one instance per tuft.
#pragma once

#include "grown/grown_scene.h"
#include "grown/tuft_mesh.h"

#include "engine/render_types.h"
#include "growth/scene/understory.h"

#include <span>
#include <vector>

namespace sylva {

struct GroundCover {
    std::vector<TuftMesh> meshes;                  // kTuftVariants per layer, layer by layer
    std::vector<engine::TreeInstanceDesc> instances; // one per tuft, naming meshes
};

// Each tree's crown seen from above: its bounds' horizontal extent, and how densely its leaves cover
// that disc (their blades' area over the disc's, at most 1).
std::vector<scene::CanopyDisc> canopyDiscs(const GrownScene& grown);

// The scene's ground cover under the grown trees' crowns. Pure: a worker may run it after an edit (an
// understory command, a terrain stroke, trees that changed) on a GrownScene no other thread changes
// meanwhile, and the frame thread hand it over with updateGroundCover() (render_scene.h).
GroundCover makeGroundCover(const GrownScene& grown);
// The same from a copy of the Document and the canopy (canopyDiscs() of the grown trees, taken where
// the trees are grown), for a worker that holds no GrownScene.
GroundCover makeGroundCover(const scene::Scene& scene, std::span<const scene::CanopyDisc> canopy);

} // namespace sylva
