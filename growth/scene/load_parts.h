// Private to sylva_scene: what the loader's files share. The loader reads a file in parts: species
// (species_read.cpp), trees (tree_read.cpp, with tree_reader.h), the scene around them
// (scene_read.cpp), the entry points (scene_load.cpp) and `sylva validate`'s whole-file check
// (file_check.cpp).
#pragma once

#include <functional>

#include "json_reader.h"
#include "scene.h"
#include "scene_load.h"

#include <string>
#include <string_view>
#include <vector>

namespace scene::detail {

inline constexpr int kFormatVersion = 1;      // species presets
inline constexpr int kSceneFormatVersion = 2; // scenes: 1, or 2 with sketched trees
inline constexpr int kMaxBudget = 1000000;
inline constexpr size_t kMaxTreeVolumes = 64;
inline constexpr size_t kMaxTemplates = 16;

double length(const Vec3& v);

// Normalizes in place, leaving a vector that is already unit length to the last bits untouched, so
// loading a saved scene gives back the same numbers. False for the zero vector.
bool normalizeKeepingUnit(Vec3& v);

// Checks "format" and "version" of a file; false (after reporting) when the rest cannot be read.
// Versions 1 to `newest` are read; `version` receives the file's.
bool readHeader(Reader& r, const Json& root, std::string_view format, int newest = kFormatVersion, int* version = nullptr);

// An "exclude" list (a scatter's or a paint stroke's): tree ids, strictly increasing, appended to
// `out`. `outOfRange` returns why an id is not one of the owner's, or empty when it is. False when `v`
// is not an array; bad ids are reported and skipped.
bool readExcludeIds(Reader& r, const Json& v, const std::string& p,
                    const std::function<std::string(uint32_t)>& outOfRange, std::vector<uint32_t>& out);

// [A-Za-z0-9_-]{1,64}: a species name (or seedName).
bool validSpeciesName(const std::string& name);

// The body of a species (inline in a scene, or under "species" in a preset file).
bool readSpeciesBody(Reader& r, const Json& j, const std::string& ptr, int budget, Species& s);

// A whole scene or species file from its parsed root, after the parse's own errors.
LoadResult sceneFromRoot(const Json& root, const std::string& fileName, std::vector<LoadError> errors);
SpeciesLoadResult speciesFromRoot(const Json& root, const std::string& fileName, std::vector<LoadError> errors);

} // namespace scene::detail
