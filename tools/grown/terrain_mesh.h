// The scene's terrain as a plain indexed triangle grid, for the renderer (uploadScene) and for export.
#pragma once

#include "growth/scene/scene.h"
#include "growth/scene/tile.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace sylva {

struct TerrainMesh {
    int cellsX = 0, cellsZ = 0;      // grid cells along x and z; (cellsX + 1) * (cellsZ + 1) vertices
    std::vector<glm::vec3> positions; // world metres, row-major: vertex (i, j) at j * (cellsX + 1) + i
    std::vector<glm::vec3> normals;   // unit, from central differences of the height field
    std::vector<uint32_t> indices;    // triangle list, counter-clockwise seen from above (+Y)
    size_t triangleCount() const { return indices.size() / 3; }
};

struct TerrainMeshOptions {
    float cellSize = 1.0f; // target cell edge in metres, > 0
    int maxCells = 512;    // cells per side at most, [1, 4096]: a huge terrain gets coarser cells
    // Only this part of the terrain rectangle (a tile's, clipToTerrain; not empty). Tiles that share an
    // edge share its vertices exactly when they have the same extent along it, as a grid's do.
    std::optional<scene::TileRect> region;
};

// Samples the terrain's height field (scene::terrainField: its noise and edits) over the terrain
// rectangle (centred on the origin, edges included), or over options.region: cells per side = clamp(ceil(size / cellSize), 1,
// maxCells), evenly spaced. Every triangle has a positive area in its x-z projection, so none is
// degenerate. Pure; thread-safe.
TerrainMesh makeTerrainMesh(const scene::Scene& scene, const TerrainMeshOptions& options = {});

} // namespace sylva
