// The shapes of ground-cover tufts (scenes/README.md, "Understory"), as the renderer's plain meshes:
// a grass tuft is a bunch of blades (leaf cards with a drawn grass-blade outline, turning about their
// axis toward the viewer); a shrub a few short stems under a dome of leaf cards. Deterministic from
// the seed. Built at the layer's mean height and its width: an instance's scale sets its own height.
#pragma once

#include "engine/render_types.h"

#include "growth/scene/understory_layer.h"

#include <cstdint>
#include <vector>

namespace sylva {

struct TuftMesh {
    std::vector<engine::TreeVertex> vertices; // stems (shrubs only)
    engine::VertexBox vertexBox;
    std::vector<uint32_t> indices;
    std::vector<engine::LeafCard> leaves;
    engine::VertexBox leafBox;
    std::vector<float> leafBlade;             // kLeafBladeStations half-widths, or empty: the leaf blade
    glm::vec3 boundsMin{0}, boundsMax{0};
    float height = 1;                         // metres: the height an instance of scale 1 has

    engine::TreeMeshDesc desc() const { return {vertices, vertexBox, indices, leaves, leafBox, leafBlade, boundsMin, boundsMax}; }
};

TuftMesh makeTuftMesh(const scene::UnderstoryLayer& layer, uint64_t seed);

} // namespace sylva
