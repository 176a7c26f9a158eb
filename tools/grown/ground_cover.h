// The scene's understory as the renderer's ground cover (Renderer::setGroundCover): the canopy the
// grown trees cast, the tufts placed under it (growth/scene/understory.h), a few tuft shapes per layer
// and one instance per tuft.
#pragma once

#include "grown/grown_scene.h"
#include "grown/tuft_mesh.h"

#include "engine/render_types.h"
#include "growth/scene/understory.h"

#include <vector>

namespace sylva {

struct GroundCover {
    std::vector<TuftMesh> meshes;                  // kTuftVariants per layer, layer by layer
    std::vector<engine::TreeInstanceDesc> instances; // one per tuft, naming meshes
};

// Each tree's crown seen from above: its bounds' horizontal extent, and how densely its leaves cover
// that disc (their blades' area over the disc's, at most 1).
std::vector<scene::CanopyDisc> canopyDiscs(const GrownScene& grown);

GroundCover makeGroundCover(const GrownScene& grown);

} // namespace sylva
