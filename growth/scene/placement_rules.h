// A species' placement rules (Species::placement; scenes/README.md, "Placement rules"): what the ground
// is like at a point, and the chance that a dart there keeps a tree of that species. Pure functions of
// the scene's terrain (through terrainHeight()), thread-safe.
#pragma once

#include "scene.h"

namespace scene {

// True when the species has a rule that can turn a dart away or move it: an altitude or slope range, a
// moisture preference or clustering. Scatters of species without rules place exactly as before.
bool hasPlacementRules(const Species& species);

// The ground's slope at (x, z) in degrees [0, 90): from central differences 0.5 m either side.
double groundSlope(const Scene& scene, double x, double z);

// How wet the ground at (x, z) is, in (-1, 1): > 0 in hollows and valleys, < 0 on ridges and tops. From
// the curvature at the hills' scale: d = max(2, featureSize / 4) m, the mean height of the four points d
// away along x and z minus the height here (Δ), as tanh(Δ / (0.05 d)). 0 on flat ground.
double groundWetness(const Scene& scene, double x, double z);

// The probability in [0, 1] that a dart at (x, z) keeps a tree with these rules: 0 outside the altitude
// or slope range, rising linearly over the soft edge (softEdge times the range's width) inside each end,
// times the moisture preference m: (1 - |m|) + |m| (1 + sign(m) w) / 2 for wetness w.
double placementAcceptance(const Scene& scene, const Placement& placement, double x, double z);

} // namespace scene
