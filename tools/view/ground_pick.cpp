#include "view/ground_pick.h"

#include "growth/scene/terrain.h"

#include <cmath>

namespace sylva {

std::optional<scene::Vec2> pickGround(const scene::Scene& scene, const PickRay& ray, float maxDistance)
{
    // March in steps that grow with the distance (a pixel's footprint), then bisect the crossing.
    auto above = [&](float t) {
        const glm::vec3 p = ray.origin + t * ray.dir;
        return p.y - scene::terrainHeight(scene, p.x, p.z);
    };
    float t0 = 0, h0 = above(0);
    if (h0 < 0)
        return std::nullopt; // under the ground
    for (float t = 0.25f; t <= maxDistance; t += std::max(0.25f, 0.01f * t)) {
        const float h = above(t);
        if (h > 0) {
            t0 = t, h0 = h;
            continue;
        }
        float lo = t0, hi = t;
        for (int i = 0; i < 24; ++i) {
            const float mid = 0.5f * (lo + hi);
            (above(mid) > 0 ? lo : hi) = mid;
        }
        const glm::vec3 p = ray.origin + hi * ray.dir;
        if (!scene::onTerrain(scene.terrain, p.x, p.z))
            return std::nullopt;
        return scene::Vec2{double(p.x), double(p.z)};
    }
    return std::nullopt;
}

} // namespace sylva
