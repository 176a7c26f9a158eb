// Private to sylva_scene: the scattered and painted trees of a Document, after its brush strokes
// (paint.cpp): what expansion grows besides the explicit trees, and what edits of such a tree start from.
#pragma once

#include "load_error.h"
#include "scene.h"

#include <optional>
#include <string>
#include <vector>

namespace scene::detail {

struct PlacedTree {
    uint32_t id = 0;
    Vec2 position{};
    const Species* species = nullptr;
    uint64_t seed = 0;     // hash64(scene seed, id), or what a reseed stroke gave it
    int scatter = -1;      // the scatter that placed it, or -1
    int stroke = -1;       // the paint stroke that placed it, or -1
    bool excluded = false; // in its scatter's or stroke's exclude: placed (it keeps its room), not grown
};

struct PlacedTrees {
    std::vector<PlacedTree> trees; // standing after every stroke, excluded ones included
    bool ok = false;               // false: errors says why (a scatter that cannot place its trees, ...)
};

// Every scatter planned, then every stroke applied in order.
PlacedTrees placeTrees(const Scene& scene, const std::string& fileName, std::vector<LoadError>& errors);

// Tree `id` of that list alone (nullopt when no scattered or painted tree stands with that id, or on
// errors): a scattered tree costs its scatter's plan and a look at the erase, thin and reseed strokes;
// a painted one, placeTrees().
std::optional<PlacedTree> placedTree(const Scene& scene, uint32_t id, const std::string& fileName,
                                     std::vector<LoadError>& errors);

// The paint stroke whose id range holds `id`, or -1.
int strokeOf(const Scene& scene, uint32_t id);

} // namespace scene::detail
