// Scene expansion: explicit trees, species and scatters become one growth::TreeSpec per tree.
//
// Deterministic: the result depends only on the Document (DESIGN.md sections 2 and 4; every random
// choice comes from a Pcg32 seeded by hash64 of the scene seed, tree ids and fixed salts, documented in
// scenes/README.md). Pure and thread-safe; never throws for a Document the loader accepted.
#pragma once

#include "load_error.h"
#include "scene.h"

#include "growth/tree_spec.h"

#include <glm/vec3.hpp>

#include <cstdint>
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

// Degrees to radians and the tropisms given; the other parameters as they are.
growth::VolumeParams toVolumeParams(const GrowthParams& params, double gravitropism, double phototropism);

// The same with the lower ends of the tropism ranges (an explicit volume's fixed values).
growth::VolumeParams toVolumeParams(const GrowthParams& params);

// An explicit tree's volumes as growth volumes: each derived from its form (makeVolume or
// volumeFromLines), kind, parent and attach set, stacked volumes aligned on their parents (stackOn)
// in index order. Requires volumes the loader accepted.
std::vector<growth::Volume> toGrowthVolumes(const std::vector<Volume>& volumes);

// A species tree's volumes drawn from Pcg32(hash64(seed, 0x5bec1e5)): the stack count, then per level
// height, bottom width, top width, tilt, lean azimuth, gravitropism and phototropism, in that order.
// Level 0 grows from the origin, level k > 0 from the top centre of level k - 1 (stacked on it).
std::vector<growth::Volume> speciesVolumes(const Species& species, uint64_t seed);

// FNV-1a 64 of a species name: seeds its templates (hash64(hash64(sceneSeed, this), variant)).
uint64_t nameHash(std::string_view name);

} // namespace scene
