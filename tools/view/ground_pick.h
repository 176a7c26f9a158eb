// Where a view ray meets the terrain: what the ecosystem tool paints, places and sculpts on.
#pragma once

#include "view/picking.h"

#include "growth/scene/scene.h"

#include <optional>

namespace sylva {

// The first point where `ray` goes below the ground of `scene`, as world [x, z] metres on the terrain
// rectangle, within `maxDistance` metres of the ray's origin; nullopt when it meets none.
std::optional<scene::Vec2> pickGround(const scene::Scene& scene, const PickRay& ray, float maxDistance = 3000.0f);

} // namespace sylva
