// A tile of a scene: a rectangle of the ground whose trees grow and export on their own (sylva grow
// and sylva export --tile), so that a world too big for one machine is baked as independent jobs whose
// trees together are exactly the whole scene's (docs/tiles.md).
#pragma once

#include "growth/scene/scene.h"

#include <cstdint>
#include <optional>
#include <string>

namespace scene {

// [x0, x1) x [z0, z1), world metres; a tree belongs to the tile its base stands in. Edges may be
// infinite (a grid's outer tiles).
struct TileRect {
    double x0 = 0, z0 = 0, x1 = 0, z1 = 0;
    bool contains(double x, double z) const { return x >= x0 && x < x1 && z >= z0 && z < z1; }
    bool empty() const { return !(x0 < x1 && z0 < z1); } // also for NaN edges
    bool operator==(const TileRect&) const = default;
};

struct TileGrid {
    uint32_t columns = 1, rows = 1; // along x, along z; columns * rows tiles
};

// The grid for `count` tiles: columns * rows = count with the cells as near square on the terrain as
// count's divisors allow.
TileGrid tileGrid(const Terrain& terrain, uint32_t count);

// Tile `index` of `count` (index < count): cell (index % columns, index / columns) of tileGrid, its
// inner edges at even divisions of the terrain and its outer edges at infinity, so that the tiles of
// any count partition the plane: every tree, on the terrain or off it, falls in exactly one.
TileRect gridTile(const Terrain& terrain, uint32_t index, uint32_t count);

// The tile's part of the terrain rectangle (centred on the origin); empty() when none.
TileRect clipToTerrain(const TileRect& tile, const Terrain& terrain);

// What --tile names, before the scene is read: tile `index` of `count` (count > 0), or `rect`.
struct TileChoice {
    uint32_t index = 0, count = 0;
    TileRect rect;
};
TileRect resolveTile(const TileChoice& choice, const Terrain& terrain);

// "I/N" (decimal, 0 <= I < N <= kMaxTiles) or "X0,Z0,X1,Z1" (finite metres, X0 < X1, Z0 < Z1);
// anything else: nullopt and `error` says why.
constexpr uint32_t kMaxTiles = 1u << 20;
std::optional<TileChoice> parseTile(const std::string& text, std::string& error);

} // namespace scene
