// The strict scene loader: a whole valid Document or every problem found, never half a scene.
//
// Everything in scenes/README.md is checked: unknown and duplicate keys, types, ranges, exact array
// lengths, integers where integers are required, non-finite numbers (1e999), nesting deeper than
// 128 levels, references (parents, species, presets) and cross-field limits (branch budget, ids,
// whether a scatter can fit). Never throws and never crashes on any input bytes. Thread-safe.
#pragma once

#include "load_error.h"
#include "scene.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace scene {

struct LoadResult {
    std::optional<Scene> scene;    // set exactly when errors is empty
    std::vector<LoadError> errors; // in file order where that is known
};

// Reads and parses a `sylva-scene` file through the bounded reader (bounded_read.h). A file that
// cannot be read gives one error: "cannot open: <strerror>", "not a regular file (a folder)", "too
// large: ...". Presets resolve relative to the file's folder. Running out of memory is an error
// ("out of memory while loading"), not an exception.
LoadResult loadScene(const std::filesystem::path& path);

// Parses scene text; `fileName` names the text in errors and locates presets (relative to its folder).
LoadResult parseScene(std::string_view text, std::string fileName);

struct SpeciesLoadResult {
    std::optional<Species> species; // preset unset; set exactly when errors is empty
    std::vector<LoadError> errors;
};

// A `sylva-species` preset file on its own (checked against the largest branch budget, 1000000).
SpeciesLoadResult loadSpeciesFile(const std::filesystem::path& path);
SpeciesLoadResult parseSpeciesFile(std::string_view text, std::string fileName);

struct TreeCheck {
    std::optional<Tree> tree;      // set exactly when errors is empty: the tree as loading it back gives
    std::vector<LoadError> errors; // located at `pointer` inside `fileName`
};

// Checks one tree as the loader checks a tree of `scene` (ranges, shapes, the volume graph, its species
// and position against the scene's species, terrain and branch budget), by writing it as the saver
// would and reading it back. Not checked: whether its id is unique. What edit commands use, so an edited
// Document always saves and loads back equal. Thread-safe.
TreeCheck checkTree(const Scene& scene, const Tree& tree, const std::string& fileName, const std::string& pointer);

// What `sylva validate` does for one file: loads it as a scene or a species preset (by its "format"),
// checks a scene's work estimate against the budget (work_estimate.h; `sylva grow`'s limits), expands it
// (expand.h) to catch what only expansion finds, and summarises it in one line.
struct FileCheck {
    std::vector<LoadError> errors;
    std::string summary; // "scene: 4 species, 2 trees, 1 scatter, 302 trees in all" or "species preset: oak"
    std::string estimate; // a scene's work estimate (work_estimate.h, describeWork); empty for a preset
};
FileCheck checkFile(const std::filesystem::path& path);

} // namespace scene
