// Scene expansion: explicit trees, species and scatters become one growth::TreeSpec per tree.
//
// Deterministic: the result depends only on the Document (docs/growth_model.md and docs/forest.md, "Seeds";
// every random choice comes from a Pcg32 seeded by hash64 of the scene seed, tree ids and fixed salts,
// documented in scenes/README.md). Pure and thread-safe; never throws for a Document the loader accepted.
#pragma once

#include "load_error.h"
#include "scene.h"

#include "growth/tree_spec.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace scene {

struct ExpandedTree {
    uint32_t id = 0;
    std::string species;     // the species name; empty for a tree given only by volumes
    glm::dvec3 position{0};  // world metres, y on the terrain
    float rotation = 0;      // radians about +Y, applied to the grown tree
    float scale = 1;         // uniform instance scale (0.85-1.15 for a variant, else 1)
    int variant = -1;        // template index of a species with variants, -1 for a unique tree
    uint64_t templateKey = 0; // equal for trees that share a grown template (grow once, instance)
    growth::TreeSpec spec;   // tree-local volumes, seed, light, branch budget; validateSpec() passes
};

struct ExpandResult {
    std::vector<ExpandedTree> trees; // sorted by id; empty when errors is not
    std::vector<LoadError> errors;   // e.g. a scatter that could not place all its trees
};

// `fileName` names the scene in errors.
ExpandResult expandScene(const Scene& scene, const std::string& fileName = {});

// The tree `id` alone, without expanding the others: trees holds exactly the element expandScene()
// gives for that id, or errors says why not (no such tree: "no tree with id N"; a scatter that cannot
// place its trees, as expandScene() reports it). A scattered tree costs one placement of its scatter.
ExpandResult expandTree(const Scene& scene, uint32_t id, const std::string& fileName = {});

// Ids of the trees that stand or grow differently in `after` than in `before` (both sorted by id, as
// expandScene() gives them): added, removed, moved, turned, rescaled, of another species, template or
// spec (growth::sameSpec). Sorted. What a scene-wide command (ApplyResult::wholeScene) changed.
std::vector<uint32_t> changedTrees(const std::vector<ExpandedTree>& before, const std::vector<ExpandedTree>& after);

// True when the Document has a tree `id`: an explicit one, or a scattered or painted one not excluded
// (nor erased or thinned by a stroke). With brush strokes, a painted id costs evaluating them.
bool hasTree(const Scene& scene, uint32_t id);

struct UniqueTreeResult {
    std::optional<Tree> tree;      // unset exactly when errors is not empty
    int treeIndex = -1;            // the explicit tree it is (or replaces) in scene.trees, or -1
    int scatter = -1;              // the scatter that placed it, for a scattered tree; else -1
    int stroke = -1;               // the paint stroke that placed it, for a painted tree; else -1
    std::vector<LoadError> errors;
};

// Tree `id` as an explicit tree with its own volumes: itself when it has volumes; else the volumes
// expansion gives it (its species' drawn levels as generated frusta with fixed tropisms), its position,
// and a seed, rotation and scale only where they differ from what an explicit tree defaults to, so
// that expanding the result gives the same spec, position, rotation and scale. What editing a
// scattered or species tree first does (edit_command.h).
UniqueTreeResult uniqueTree(const Scene& scene, uint32_t id, const std::string& fileName = {});

// Degrees to radians and the tropisms given; the other parameters as they are.
growth::VolumeParams toVolumeParams(const GrowthParams& params, double gravitropism, double phototropism);

// The same with the lower ends of the tropism ranges (an explicit volume's fixed values).
growth::VolumeParams toVolumeParams(const GrowthParams& params);

// An explicit tree's volumes as growth volumes: each derived from its form (makeVolume or
// volumeFromLines), kind, parent and attach set, stacked volumes aligned on their parents (stackOn)
// in index order. Requires volumes the loader accepted.
std::vector<growth::Volume> toGrowthVolumes(const std::vector<Volume>& volumes);

// speciesVolumes() as Document volumes (floats widened to double, so toGrowthVolumes() of them is
// bit-identical to speciesVolumes()): generated frusta, level k > 0 stacked on k - 1, tropisms fixed.
std::vector<Volume> speciesTreeVolumes(const Species& species, uint64_t seed, std::optional<double> age = std::nullopt);

// A species tree's volumes drawn from Pcg32(hash64(seed, 0x5bec1e5)): the stack count, then per level
// height, bottom width, top width, tilt, lean azimuth, gravitropism and phototropism, in that order.
// Level 0 grows from the origin, level k > 0 from the top centre of level k - 1 (stacked on it).
// At an age (`age`, else speciesAge()): heights and widths times age^0.7, bud counts times age^0.5.
std::vector<growth::Volume> speciesVolumes(const Species& species, uint64_t seed, std::optional<double> age = std::nullopt);

// The age a species gives a tree of template seed `seed`: drawn from Pcg32(hash64(seed, 0xa9e5)) in the
// species' age range; nullopt when the species has none (the template at its full size).
std::optional<double> speciesAge(const Species& species, uint64_t seed);

// FNV-1a 64 of a species' seed name (speciesSeedName()): seeds its templates (hash64(hash64(sceneSeed, this),
// variant)).
uint64_t nameHash(std::string_view name);

} // namespace scene
