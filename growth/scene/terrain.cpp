#include "terrain.h"

#include "terrain_field.h"

#include "growth/rng.h"

#include <cmath>

namespace scene {
namespace {

// Lattice value in [-1, 1): the top 53 bits of the hash as a double.
double latticeValue(uint64_t seed, int64_t ix, int64_t iz)
{
    uint64_t h = growth::hash64(seed, uint64_t(ix), uint64_t(iz));
    return double(h >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

double quintic(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

double valueNoise(uint64_t seed, double x, double z)
{
    double fx = std::floor(x);
    double fz = std::floor(z);
    auto ix = int64_t(fx);
    auto iz = int64_t(fz);
    double tx = quintic(x - fx);
    double tz = quintic(z - fz);
    double v00 = latticeValue(seed, ix, iz);
    double v10 = latticeValue(seed, ix + 1, iz);
    double v01 = latticeValue(seed, ix, iz + 1);
    double v11 = latticeValue(seed, ix + 1, iz + 1);
    double a = v00 + (v10 - v00) * tx;
    double b = v01 + (v11 - v01) * tx;
    return a + (b - a) * tz;
}

constexpr int kOctaves = 4;

} // namespace

uint64_t terrainSeed(const Scene& scene)
{
    return scene.terrain.seed ? *scene.terrain.seed : growth::hash64(scene.seed, 0x7e77a1eull);
}

float noiseHeight(const Terrain& terrain, uint64_t seed, float x, float z)
{
    if (terrain.height == 0.0)
        return 0.0f;
    double px = double(x) / terrain.featureSize;
    double pz = double(z) / terrain.featureSize;
    double sum = 0.0;
    double norm = 0.0;
    double amplitude = 1.0;
    for (int octave = 0; octave < kOctaves; ++octave) {
        sum += amplitude * valueNoise(growth::hash64(seed, uint64_t(octave)), px, pz);
        norm += amplitude;
        amplitude *= 0.5;
        px *= 2.0;
        pz *= 2.0;
    }
    return float(terrain.height * sum / norm);
}

float terrainHeight(const Terrain& terrain, uint64_t seed, float x, float z)
{
    if (terrain.edits.empty())
        return noiseHeight(terrain, seed, x, z);
    return terrainField(terrain, seed)->height(x, z);
}

float terrainHeight(const Scene& scene, float x, float z)
{
    return terrainHeight(scene.terrain, terrainSeed(scene), x, z);
}

bool onTerrain(const Terrain& terrain, double x, double z)
{
    return std::abs(x) <= 0.5 * terrain.size[0] && std::abs(z) <= 0.5 * terrain.size[1];
}

} // namespace scene
