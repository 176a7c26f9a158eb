// The ground: deterministic value-noise fBm over a rectangle centred on the origin, changed by the
// terrain's edits (brush strokes: terrain_field.h).
//
// The noise's heights are in metres, within [-height, +height] of y = 0; flat (exactly 0) when
// height == 0 (edits may take the ground anywhere). The
// noise is our own (a hash64 lattice, quintic interpolation, 4 octaves of lacunarity 2 and gain 0.5),
// so a seed gives the same ground with every compiler and standard library. The field is defined
// everywhere; Terrain::size only says which part the scene uses. Thread-safe.
#pragma once

#include "scene.h"

#include <cstdint>

namespace scene {

// The terrain's noise seed: terrain.seed when given, else hash64(scene.seed, 0x7e77a1e).
uint64_t terrainSeed(const Scene& scene);

// The noise alone (the terrain's edits left out): height in metres at world (x, z) metres.
float noiseHeight(const Terrain& terrain, uint64_t seed, float x, float z);

// Height in metres at world (x, z) metres of `terrain` with noise seed `seed`: the noise, changed by
// the terrain's edits (terrain_field.h). With edits this finds the built field in a small cache on every
// call: code that asks many times holds terrainField() itself.
float terrainHeight(const Terrain& terrain, uint64_t seed, float x, float z);

// The same with the scene's terrain and terrainSeed(scene).
float terrainHeight(const Scene& scene, float x, float z);

// True when world (x, z) lies on the terrain rectangle (edges included).
bool onTerrain(const Terrain& terrain, double x, double z);

} // namespace scene
