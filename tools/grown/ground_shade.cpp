#include "grown/ground_shade.h"

#include <algorithm>
#include <cmath>

namespace sylva {
namespace {

constexpr float kCrownRadius = 3.0f; // metres: the shipped species' crowns are 2.5 to 7.5 m wide

} // namespace

GroundShade makeGroundShade(const GrownScene& grown, const TerrainMesh& terrain)
{
    const size_t n = terrain.positions.size();
    GroundShade shade{std::vector<float>(n, 0.0f), std::vector<float>(n, 0.0f)};
    if (n == 0)
        return shade;
    float lo = INFINITY, hi = -INFINITY;
    for (const glm::vec3& p : terrain.positions) {
        lo = std::min(lo, p.y);
        hi = std::max(hi, p.y);
    }
    for (size_t i = 0; i < n; ++i)
        shade.altitude[i] = hi > lo ? (terrain.positions[i].y - lo) / (hi - lo) : 0.5f;

    // The grid's extent and spacing (makeTerrainMesh: row-major, evenly spaced, centred on the origin).
    const size_t columns = size_t(terrain.cellsX) + 1, rows = size_t(terrain.cellsZ) + 1;
    const float x0 = terrain.positions.front().x, z0 = terrain.positions.front().z;
    const float dx = (terrain.positions.back().x - x0) / float(std::max(terrain.cellsX, 1));
    const float dz = (terrain.positions.back().z - z0) / float(std::max(terrain.cellsZ, 1));
    if (!(dx > 0) || !(dz > 0))
        return shade;
    for (size_t t = 0; t < grown.trees.size(); ++t) {
        // A typical crown's radius at the tree's scale, not its grown bounds: a tree regrown in the
        // window (Renderer::updateTreeMesh) then leaves the ground as a whole upload would draw it.
        // The floor fades out to 1.4 times that.
        const float radius = kCrownRadius * grown.trees[t].scale;
        if (!(radius > 0))
            continue;
        const float cx = float(grown.trees[t].position.x), cz = float(grown.trees[t].position.z);
        const float reach = 1.4f * radius;
        const int i0 = std::max(0, int(std::floor((cx - reach - x0) / dx)));
        const int i1 = std::min(int(columns) - 1, int(std::ceil((cx + reach - x0) / dx)));
        const int j0 = std::max(0, int(std::floor((cz - reach - z0) / dz)));
        const int j1 = std::min(int(rows) - 1, int(std::ceil((cz + reach - z0) / dz)));
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) {
                const size_t v = size_t(j) * columns + size_t(i);
                const float d = std::hypot(terrain.positions[v].x - cx, terrain.positions[v].z - cz);
                const float c = std::clamp((reach - d) / (reach - 0.6f * radius), 0.0f, 1.0f);
                shade.forest[v] = std::min(1.0f, shade.forest[v] + c * c * (3 - 2 * c));
            }
    }
    return shade;
}

} // namespace sylva
