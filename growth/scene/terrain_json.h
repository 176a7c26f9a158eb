// Private to sylva_scene: the "terrain" object and its brush strokes (scenes/README.md, "Terrain") read
// with the loader's Reader and written in the saver's form; the terrain commands read the same.
#pragma once

#include "json_reader.h"
#include "json_write.h"

#include <string>

namespace scene::detail {

inline constexpr size_t kMaxTerrainEdits = 1000;
inline constexpr size_t kMaxEditPoints = 1000;
inline constexpr Bounds kResolution = {0.1, 1000};
inline constexpr Bounds kTerrainSize = {0, 100000, true};
inline constexpr Bounds kTerrainHeight = {0, 1000};
inline constexpr Bounds kFeatureSize = {0, 100000, true};

// The whole "terrain" object into `out` (the keys not given keep its values).
bool readTerrain(Reader& r, const Json& j, const std::string& ptr, Terrain& out);

// One edit: {"kind", "path", "radius"?, "strength"?, "falloff"?}.
bool readTerrainEdit(Reader& r, const Json& j, const std::string& ptr, TerrainEdit& out);

// "raise", "lower", "smooth", "flatten".
const char* terrainEditKindName(TerrainEditKind kind);

OrderedJson terrainJson(const Terrain& terrain);
OrderedJson terrainEditJson(const TerrainEdit& edit);

} // namespace scene::detail
