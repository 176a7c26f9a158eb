// What the ground's shading needs to know per terrain vertex besides its position (shaders/ground.glsl):
// how much tree canopy is over it (forest floor under crowns, meadow in the open) and its altitude
// within the terrain's range. Looks only: nothing here changes a tree or the terrain.
#pragma once

#include "grown/grown_scene.h"
#include "grown/terrain_mesh.h"

#include <vector>

namespace sylva {

struct GroundShade {
    std::vector<float> forest;   // per vertex, [0, 1]: canopy cover, 1 within a typical crown's radius of a
                                 // trunk (3 m at scale 1), fading out past its rim
    std::vector<float> altitude; // per vertex, [0, 1]: 0 at the lowest vertex, 1 at the highest
};

// From the trees' places and scales only, so a regrown tree does not change the ground. Pure;
// O(vertices + trees x the vertices under a crown).
GroundShade makeGroundShade(const GrownScene& grown, const TerrainMesh& terrain);

} // namespace sylva
