// Private to sylva_scene: where a scatter's trees stand and of which species (made for all of them,
// excluded ones too, so excluding one moves no other), and the darts that scatters with placement rules
// and paint strokes share.
#pragma once

#include "load_error.h"
#include "scene.h"

#include "growth/rng.h"

#include <string>
#include <vector>

namespace scene::detail {

struct ScatterPlan {
    std::vector<Vec2> points;
    std::vector<const Species*> species; // per point
    bool ok = false;
};

// Scatter i's plan, or errors (a scatter that cannot place all its trees, an unknown species). Without
// placement rules among its species: Poisson-disk points (scatter.h), then species by weight from
// hash64(seed, 0x5be5). With rules: darts from their own stream, hash64(seed, 0x7a1ed5ca) (scenes/README.md, "Placement rules").
ScatterPlan planScatter(const Scene& scene, size_t i, const std::string& fileName, std::vector<LoadError>& errors);

// The six uniform [0, 1) draws of one dart, in this order.
struct Dart {
    double species = 0; // picks the species by weight
    double cluster = 0; // below the species' clustering: thrown near a parent tree
    double a = 0, b = 0; // the position (in the area or cell), or angle and distance around the parent
    double parent = 0;  // which parent
    double keep = 0;    // kept when below the acceptance (falloff, placement rules)
};
Dart drawDart(growth::Pcg32& rng);

// Puts a scatter's or paint stroke's weights (and their species, same order) in the order of the
// species' seed names: the draw order, so renaming a species changes no pick (the weights' own order,
// by name, unless a species was renamed).
void orderBySeedName(std::vector<SpeciesWeight>& weights, std::vector<const Species*>& species);

// The index in `weights` that u in [0, 1) picks in proportion to the weights (whose sum is `total`).
size_t pickWeighted(const std::vector<SpeciesWeight>& weights, double total, double u);

// A clustered dart: with the species' clustering above d.cluster and parents to spread from, a point
// 1 to 2.5 minDistance from one of them at a random angle (true); else false (throw it evenly).
bool clusterDart(const Species& species, const Dart& d, const std::vector<Vec2>& parents, double minDistance, Vec2& out);

} // namespace scene::detail
