#include "grown/terrain_mesh.h"

#include "growth/scene/terrain_field.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace sylva {

TerrainMesh makeTerrainMesh(const scene::Scene& scene, const TerrainMeshOptions& options)
{
    assert(options.cellSize > 0 && options.maxCells >= 1 && options.maxCells <= 4096);
    const double sizeX = scene.terrain.size[0], sizeZ = scene.terrain.size[1];
    auto cellsFor = [&](double size) {
        double cells = std::ceil(size / double(options.cellSize));
        return int(std::clamp(cells, 1.0, double(options.maxCells)));
    };
    const scene::TileRect area = options.region.value_or(scene::TileRect{-sizeX / 2, -sizeZ / 2, sizeX / 2, sizeZ / 2});
    assert(!area.empty());
    // Grid line k of `cells` from lo to hi; the last is hi itself, so that neighbouring tiles meet exactly.
    auto gridLine = [](double lo, double hi, size_t k, int cells) {
        return float(k == size_t(cells) ? hi : lo + (hi - lo) * double(k) / double(cells));
    };
    TerrainMesh mesh;
    mesh.cellsX = cellsFor(area.x1 - area.x0);
    mesh.cellsZ = cellsFor(area.z1 - area.z0);
    const std::shared_ptr<const scene::TerrainField> field = scene::terrainField(scene);
    const float stepX = float((area.x1 - area.x0) / mesh.cellsX), stepZ = float((area.z1 - area.z0) / mesh.cellsZ);
    auto height = [&](float x, float z) { return field->height(x, z); };

    const size_t columns = size_t(mesh.cellsX) + 1, rows = size_t(mesh.cellsZ) + 1;
    mesh.positions.reserve(columns * rows);
    mesh.normals.reserve(columns * rows);
    for (size_t j = 0; j < rows; ++j) {
        // Computed from the index, not accumulated, so the far edge lands exactly on the area's.
        float z = gridLine(area.z0, area.z1, j, mesh.cellsZ);
        for (size_t i = 0; i < columns; ++i) {
            float x = gridLine(area.x0, area.x1, i, mesh.cellsX);
            mesh.positions.push_back({x, height(x, z), z});
            // The field is defined beyond the rectangle, so edge normals use central differences too.
            float dx = (height(x + stepX, z) - height(x - stepX, z)) / (2 * stepX);
            float dz = (height(x, z + stepZ) - height(x, z - stepZ)) / (2 * stepZ);
            mesh.normals.push_back(glm::normalize(glm::vec3(-dx, 1.0f, -dz)));
        }
    }
    mesh.indices.reserve(size_t(mesh.cellsX) * size_t(mesh.cellsZ) * 6);
    for (size_t j = 0; j < rows - 1; ++j) {
        for (size_t i = 0; i < columns - 1; ++i) {
            uint32_t v00 = uint32_t(j * columns + i), v10 = v00 + 1;
            uint32_t v01 = uint32_t(v00 + columns), v11 = v01 + 1;
            mesh.indices.insert(mesh.indices.end(), {v00, v01, v10, v10, v01, v11});
        }
    }
    return mesh;
}

} // namespace sylva
