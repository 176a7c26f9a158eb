// Painted trees (Scene::paint; scenes/README.md, "Painting"): how many darts a paint stroke throws, and
// which ids a Document has given away. Pure functions, thread-safe.
#pragma once

#include "scene.h"

#include <cstdint>
#include <optional>

namespace scene {

// Most darts one paint stroke may throw, and all of a Document's strokes together.
inline constexpr int64_t kMaxStrokeDarts = 200000;
inline constexpr int64_t kMaxPaintDarts = 1000000;

// The darts a paint stroke throws: round(density / 10000 x the area of the swath's cells), the cells
// being the squares of a quarter radius that the swath touches. Dart k, when kept, is tree firstId + k,
// so the stroke's ids are firstId .. firstId + paintDarts() - 1. 0 for other kinds. Requires a stroke
// the loader accepted (its path no longer than 10000 radii).
int64_t paintDarts(const Stroke& stroke);

// True when `id` is given away: an explicit tree's, or in a scatter's or paint stroke's id range and
// not in its exclude list (whether or not a tree stands there now: an erased tree's id stays taken).
// A new tree needs an id for which this is false.
bool idTaken(const Scene& scene, uint32_t id);

// Tree `id` as an explicit tree that expands exactly as it does now: an explicit tree as it is; a
// scattered or painted tree as a tree of its species at its place, with a seed only where it differs
// from hash64(scene seed, id) (a reseeded tree). What placeTree makes of such a tree. nullopt when the
// Document has no tree `id`.
std::optional<Tree> explicitTreeOf(const Scene& scene, uint32_t id);

// explicitTreeOf() with the id `newId` and the seed pinned, so it grows the same tree: a duplicate,
// to be placed with AddTree (its id must be free: idTaken()).
std::optional<Tree> duplicateOf(const Scene& scene, uint32_t id, uint32_t newId);

// One more than the largest id any explicit tree, scatter or paint stroke holds (0 for an empty
// scene): where a new stroke's firstId can start. Saturates at 4294967295.
uint32_t nextFreeId(const Scene& scene);

} // namespace scene
