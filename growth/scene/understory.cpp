#include "understory.h"

#include "terrain.h"

#include "growth/rng.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace scene {
namespace {

// The understory's own hash salts: no draw here shares a stream with trees, scatters or the terrain.
constexpr uint64_t kLayerSalt = 0x0de57047ull;
constexpr uint64_t kPatchSalt = 0x9a7c4e5ull;
enum Draw : uint64_t { kJitterX = 0x75f1, kJitterZ, kKeep, kHeight, kTurn, kVariant };

constexpr double kPi = 3.14159265358979323846;
constexpr double kSlopeEdge = 5;     // degrees over which a layer thins below its maxSlope
constexpr double kCanopyCell = 8;    // metres: the canopy lookup grid
constexpr double kCrownCore = 0.7;   // a crown shades fully within this fraction of its radius
constexpr double kPatchEdge = 0.08;  // noise units over which a patch fades out

// Uniform in [0, 1) from the top 53 bits.
double unit(uint64_t h) { return double(h >> 11) * (1.0 / 9007199254740992.0); }

double smoothstep(double a, double b, double x)
{
    double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

uint64_t nameHash(const std::string& name)
{
    uint64_t h = 0xcbf29ce484222325ull; // FNV-1a
    for (unsigned char c : name)
        h = (h ^ c) * 0x100000001b3ull;
    return h;
}

// Value noise in [0, 1]: a hash lattice, smoothstep between its points.
double valueNoise(uint64_t seed, double x, double z)
{
    double fx = std::floor(x), fz = std::floor(z);
    auto ix = int64_t(fx), iz = int64_t(fz);
    double tx = smoothstep(0, 1, x - fx), tz = smoothstep(0, 1, z - fz);
    auto at = [&](int64_t a, int64_t b) { return unit(growth::hash64(seed, uint64_t(a), uint64_t(b))); };
    double a = at(ix, iz) + (at(ix + 1, iz) - at(ix, iz)) * tx;
    double b = at(ix, iz + 1) + (at(ix + 1, iz + 1) - at(ix, iz + 1)) * tx;
    return a + (b - a) * tz;
}

// Distance from (x, z) to a stroke's path (a point or a polyline).
double pathDistance(const CoverStroke& s, double x, double z)
{
    double best = INFINITY;
    for (size_t i = 0; i < s.path.size(); ++i) {
        const auto& a = s.path[i];
        const auto& b = s.path[std::min(i + 1, s.path.size() - 1)];
        double dx = b[0] - a[0], dz = b[1] - a[1];
        double len2 = dx * dx + dz * dz;
        double t = len2 > 0 ? std::clamp(((x - a[0]) * dx + (z - a[1]) * dz) / len2, 0.0, 1.0) : 0.0;
        double ex = x - (a[0] + t * dx), ez = z - (a[1] + t * dz);
        best = std::min(best, ex * ex + ez * ez);
    }
    return std::sqrt(best);
}

// A stroke's weight at (x, z): 1 in its core, fading to 0 at its radius.
double strokeWeight(const CoverStroke& s, double x, double z)
{
    double d = pathDistance(s, x, z);
    if (d >= s.radius)
        return 0;
    double core = s.radius * (1.0 - s.falloff);
    return d <= core ? 1.0 : 1.0 - smoothstep(core, s.radius, d);
}

double patchFactor(const UnderstoryLayer& layer, uint64_t seed, double x, double z)
{
    if (layer.patchSize <= 0 || layer.patchCover >= 1)
        return 1;
    double px = x / layer.patchSize, pz = z / layer.patchSize;
    uint64_t s = growth::hash64(seed, kPatchSalt);
    double n = (2.0 * valueNoise(s, px, pz) + valueNoise(growth::hash64(s, 1), 2.0 * px, 2.0 * pz)) / 3.0;
    double t = 1.0 - layer.patchCover;
    return smoothstep(t - kPatchEdge, t + kPatchEdge, n);
}

double slopeFactor(const Scene& scene, const UnderstoryLayer& layer, double x, double z)
{
    if (layer.maxSlope >= 90)
        return 1;
    double slope = terrainSlope(scene, x, z);
    if (slope > layer.maxSlope)
        return 0;
    double edge = std::min(kSlopeEdge, layer.maxSlope);
    return edge > 0 ? std::min(1.0, (layer.maxSlope - slope) / edge) : 1.0;
}

// The discs reaching each cell of a grid over the terrain, for the canopy's density at a point.
class CanopyGrid {
public:
    CanopyGrid(const Terrain& t, std::span<const CanopyDisc> discs) : discs_(discs)
    {
        x0_ = -0.5 * t.size[0];
        z0_ = -0.5 * t.size[1];
        nx_ = std::max<int64_t>(1, int64_t(std::ceil(t.size[0] / kCanopyCell)));
        nz_ = std::max<int64_t>(1, int64_t(std::ceil(t.size[1] / kCanopyCell)));
        cells_.resize(size_t(nx_ * nz_));
        for (uint32_t i = 0; i < discs.size(); ++i) {
            const CanopyDisc& d = discs[i];
            if (!(d.radius > 0) || !(d.density > 0))
                continue;
            int64_t ax = cell(d.x - d.radius, x0_, nx_), bx = cell(d.x + d.radius, x0_, nx_);
            int64_t az = cell(d.z - d.radius, z0_, nz_), bz = cell(d.z + d.radius, z0_, nz_);
            for (int64_t iz = az; iz <= bz; ++iz)
                for (int64_t ix = ax; ix <= bx; ++ix)
                    cells_[size_t(iz * nx_ + ix)].push_back(i);
        }
    }

    // The densest crown over (x, z), fading over its outer rim.
    double density(double x, double z) const
    {
        double best = 0;
        for (uint32_t i : cells_[size_t(cell(z, z0_, nz_) * nx_ + cell(x, x0_, nx_))]) {
            const CanopyDisc& d = discs_[i];
            double r = std::hypot(x - d.x, z - d.z) / d.radius;
            if (r < 1)
                best = std::max(best, std::min(d.density, 1.0) * (1.0 - smoothstep(kCrownCore, 1.0, r)));
        }
        return best;
    }

private:
    static int64_t cell(double v, double origin, int64_t n)
    {
        return std::clamp<int64_t>(int64_t(std::floor((v - origin) / kCanopyCell)), 0, n - 1);
    }

    std::span<const CanopyDisc> discs_;
    double x0_ = 0, z0_ = 0;
    int64_t nx_ = 1, nz_ = 1;
    std::vector<std::vector<uint32_t>> cells_;
};

struct LayerGrid {
    double x0, z0, cell;
    int64_t nx, nz;
};

LayerGrid layerGrid(const Terrain& t, const UnderstoryLayer& layer)
{
    LayerGrid g;
    g.cell = 1.0 / std::sqrt(layer.density); // one tuft a cell at full density
    g.x0 = -0.5 * t.size[0];
    g.z0 = -0.5 * t.size[1];
    g.nx = int64_t(std::ceil(t.size[0] / g.cell));
    g.nz = int64_t(std::ceil(t.size[1] / g.cell));
    return g;
}

// One row of a layer's grid: its candidates, each kept with the probability its cover gives.
void placeRow(const Scene& scene, size_t li, uint64_t seed, const CanopyGrid& canopy, const LayerGrid& g, int64_t iz,
              std::vector<Tuft>& out)
{
    const UnderstoryLayer& layer = scene.understory[li];
    for (int64_t ix = 0; ix < g.nx; ++ix) {
        uint64_t c = uint64_t(iz) * uint64_t(g.nx) + uint64_t(ix);
        auto draw = [&](Draw d) { return growth::hash64(seed, d, c); };
        double x = g.x0 + (double(ix) + unit(draw(kJitterX))) * g.cell;
        double z = g.z0 + (double(iz) + unit(draw(kJitterZ))) * g.cell;
        if (!onTerrain(scene.terrain, x, z))
            continue;
        double keep = unit(draw(kKeep));
        double p = strokeCover(layer, x, z);
        if (p <= keep)
            continue;
        p *= patchFactor(layer, seed, x, z);
        if (p > keep && layer.shade > 0)
            p *= 1.0 - layer.shade * canopy.density(x, z);
        if (p <= keep)
            continue;
        p *= slopeFactor(scene, layer, x, z); // the terrain's gradient is the dearest test: last
        if (p <= keep)
            continue;
        Tuft t;
        t.x = float(x);
        t.z = float(z);
        t.y = terrainHeight(scene, t.x, t.z);
        t.height = float(layer.height[0] + (layer.height[1] - layer.height[0]) * unit(draw(kHeight)));
        t.rotation = float(2.0 * kPi * unit(draw(kTurn)));
        t.layer = uint16_t(li);
        t.variant = uint16_t(draw(kVariant) % kTuftVariants);
        out.push_back(t);
    }
}

} // namespace

uint64_t understorySeed(const Scene& scene, size_t layer)
{
    const UnderstoryLayer& l = scene.understory[layer];
    return l.seed ? *l.seed : growth::hash64(scene.seed, kLayerSalt, nameHash(l.name));
}

double terrainSlope(const Scene& scene, double x, double z)
{
    constexpr float h = 0.25f; // metres: finer than the terrain's features, coarser than float noise
    float fx = float(x), fz = float(z);
    double gx = double(terrainHeight(scene, fx + h, fz) - terrainHeight(scene, fx - h, fz)) / (2.0 * h);
    double gz = double(terrainHeight(scene, fx, fz + h) - terrainHeight(scene, fx, fz - h)) / (2.0 * h);
    return std::atan(std::sqrt(gx * gx + gz * gz)) * (180.0 / kPi);
}

double strokeCover(const UnderstoryLayer& layer, double x, double z)
{
    double c = layer.cover;
    for (const CoverStroke& s : layer.strokes) {
        double w = strokeWeight(s, x, z);
        c = s.remove ? c * (1.0 - w) : c + w * (1.0 - c);
    }
    return c;
}

std::vector<Tuft> placeUnderstory(const Scene& scene, std::span<const CanopyDisc> canopy)
{
    std::vector<Tuft> tufts;
    if (scene.understory.empty())
        return tufts;
    CanopyGrid grid(scene.terrain, canopy);
    for (size_t li = 0; li < scene.understory.size(); ++li) {
        const LayerGrid g = layerGrid(scene.terrain, scene.understory[li]);
        const uint64_t seed = understorySeed(scene, li);
        std::vector<std::vector<Tuft>> rows(size_t(g.nz));
        tbb::parallel_for(int64_t(0), g.nz, [&](int64_t iz) { placeRow(scene, li, seed, grid, g, iz, rows[size_t(iz)]); });
        for (const std::vector<Tuft>& row : rows)
            tufts.insert(tufts.end(), row.begin(), row.end());
    }
    return tufts;
}

} // namespace scene
