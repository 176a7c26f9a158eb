// Placement of the understory (scenes/README.md, "Understory"): each layer's tufts over the terrain.
//
// A layer's cover at a point is its base `cover`, raised or lowered by its strokes in order, times its
// patch noise, a slope limit from the terrain's gradient, and a thinning under dense canopy. Candidates
// come one per cell of a grid whose cells hold one tuft at full density, each at a hashed spot in its
// cell, and each is kept with the probability its cover gives. Every draw is a hash of the layer's seed
// and the cell (their own salts), so placement never touches the trees' random streams, and rows are
// placed in parallel into fixed slots: the same scene gives the same tufts for any thread count.
//
// The canopy is a plain list of discs (tools/ derives them from the grown trees' crowns), so this
// library stays independent of grown meshes. Pure functions, thread-safe.
#pragma once

#include "scene.h"

#include <cstdint>
#include <span>
#include <vector>

namespace scene {

// A crown seen from above: centre, radius (metres) and how densely it covers its disc, [0, 1].
struct CanopyDisc {
    double x = 0, z = 0;
    double radius = 0;
    double density = 1;
};

// One tuft: its base on the ground, height and turn about +Y.
struct Tuft {
    float x = 0, y = 0, z = 0;
    float height = 0;       // metres, within the layer's height range
    float rotation = 0;     // radians
    uint16_t layer = 0;     // index into Scene::understory
    uint16_t variant = 0;   // [0, kTuftVariants): which of the layer's tuft shapes
};

inline constexpr uint16_t kTuftVariants = 4;

// A layer's seed: its own, else hash64(scene seed, 0x0de57047, hash of its name), so a layer keeps its
// tufts when other layers are added or removed.
uint64_t understorySeed(const Scene& scene, size_t layer);

// The terrain's slope at world (x, z), degrees from horizontal (central differences of its height).
double terrainSlope(const Scene& scene, double x, double z);

// The layer's cover at world (x, z) from its base cover and strokes alone, [0, 1].
double strokeCover(const UnderstoryLayer& layer, double x, double z);

// Every layer's tufts, layer by layer, row by row (z then x) within a layer. `canopy` thins layers
// under crowns by their `shade`.
std::vector<Tuft> placeUnderstory(const Scene& scene, std::span<const CanopyDisc> canopy);

} // namespace scene
