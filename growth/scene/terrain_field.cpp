#include "terrain_field.h"

#include "terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

namespace scene {

namespace {

constexpr double kMaxCellsPerSide = 2040; // the grid's bound: cells of at least max(size) / 2040
constexpr size_t kCacheEntries = 4;       // fields kept: the window flips between a few terrains (undo)
constexpr int kMaxSmoothHalf = 64;        // smooth averages over at most 129 x 129 nodes

double smoothstep(double t) { return t * t * (3.0 - 2.0 * t); }

// The brush profile at distance d from the path.
double profile(double d, double radius, double falloff)
{
    if (d >= radius)
        return 0.0;
    double inner = radius * (1.0 - falloff);
    if (d <= inner)
        return 1.0;
    return smoothstep((radius - d) / (radius - inner));
}

double segmentDistance2(double px, double pz, const Vec2& a, const Vec2& b)
{
    double ex = b[0] - a[0], ez = b[1] - a[1];
    double len2 = ex * ex + ez * ez;
    double t = len2 > 0 ? std::clamp(((px - a[0]) * ex + (pz - a[1]) * ez) / len2, 0.0, 1.0) : 0.0;
    double dx = px - (a[0] + t * ex), dz = pz - (a[1] + t * ez);
    return dx * dx + dz * dz;
}

} // namespace

TerrainField::Box TerrainField::Box::unite(const Box& o) const
{
    if (empty())
        return o;
    if (o.empty())
        return *this;
    return {std::min(i0, o.i0), std::max(i1, o.i1), std::min(j0, o.j0), std::max(j1, o.j1)};
}

TerrainField::TerrainField(const Terrain& terrain, uint64_t seed) : terrain_(terrain), seed_(seed)
{
    terrain_.edits.clear();
    if (terrain.edits.empty())
        return;
    const double halfX = 0.5 * terrain.size[0], halfZ = 0.5 * terrain.size[1];
    cell_ = std::max(terrain.resolution, std::max(terrain.size[0], terrain.size[1]) / kMaxCellsPerSide);
    grid_ = {int64_t(std::floor(-halfX / cell_)), int64_t(std::ceil(halfX / cell_)),
             int64_t(std::floor(-halfZ / cell_)), int64_t(std::ceil(halfZ / cell_))};
    // Only the nodes some stroke reaches are stored: on a large terrain a few strokes cost their area.
    for (const TerrainEdit& e : terrain.edits)
        stored_ = stored_.unite(footprint(e));
    keep_.assign(stored_.size(), 1.0f);
    change_.assign(stored_.size(), 0.0f);
    if (!stored_.empty())
        for (const TerrainEdit& e : terrain.edits)
            apply(e);
}

double TerrainField::noiseAt(int64_t i, int64_t j) const
{
    return double(noiseHeight(terrain_, seed_, float(double(i) * cell_), float(double(j) * cell_)));
}

TerrainField::Node TerrainField::at(int64_t i, int64_t j) const
{
    i = std::clamp(i, grid_.i0, grid_.i1);
    j = std::clamp(j, grid_.j0, grid_.j1);
    if (!stored_.contains(i, j))
        return {1.0, 0.0}; // no stroke reached it
    const size_t n = stored_.slot(i, j);
    return {double(keep_[n]), double(change_[n])};
}

double TerrainField::groundAt(int64_t i, int64_t j) const
{
    Node n = at(i, j);
    return n.keep * noiseAt(i, j) + n.change;
}

float TerrainField::height(float x, float z) const
{
    float noise = noiseHeight(terrain_, seed_, x, z);
    if (change_.empty())
        return noise;
    // Bilinear weights, clamped to the grid first so a point far away reads the edge without
    // overflowing an index.
    double u = std::clamp(double(x) / cell_ - double(grid_.i0), 0.0, double(grid_.width() - 1));
    double v = std::clamp(double(z) / cell_ - double(grid_.j0), 0.0, double(grid_.depth() - 1));
    double fu = std::floor(u), fv = std::floor(v);
    int64_t i = int64_t(fu) + grid_.i0, j = int64_t(fv) + grid_.j0;
    double tu = u - fu, tv = v - fv;
    Node n00 = at(i, j), n10 = at(i + 1, j), n01 = at(i, j + 1), n11 = at(i + 1, j + 1);
    auto bilinear = [&](double Node::*g) {
        double a = n00.*g + (n10.*g - n00.*g) * tu;
        double b = n01.*g + (n11.*g - n01.*g) * tu;
        return a + (b - a) * tv;
    };
    // Where no edit reached, keep is exactly 1 and change exactly 0: the noise comes back unchanged.
    return float(bilinear(&Node::keep) * double(noise) + bilinear(&Node::change));
}

// The weight of every node of `box` (row-major), from the squared distance to the nearest segment.
std::vector<double> TerrainField::weights(const TerrainEdit& edit, const Box& box) const
{
    std::vector<double> d2(box.size(), std::numeric_limits<double>::infinity());
    const size_t n = edit.path.size();
    const double r = edit.radius;
    for (size_t s = 0; s < std::max<size_t>(n - 1, 1); ++s) {
        const Vec2& a = edit.path[s];
        const Vec2& b = edit.path[std::min(s + 1, n - 1)];
        // Only the nodes within the radius of this segment's bounding box.
        int64_t si0 = std::max(box.i0, int64_t(std::ceil((std::min(a[0], b[0]) - r) / cell_)));
        int64_t si1 = std::min(box.i1, int64_t(std::floor((std::max(a[0], b[0]) + r) / cell_)));
        int64_t sj0 = std::max(box.j0, int64_t(std::ceil((std::min(a[1], b[1]) - r) / cell_)));
        int64_t sj1 = std::min(box.j1, int64_t(std::floor((std::max(a[1], b[1]) + r) / cell_)));
        for (int64_t j = sj0; j <= sj1; ++j)
            for (int64_t i = si0; i <= si1; ++i) {
                double& best = d2[size_t((j - box.j0) * box.width() + (i - box.i0))];
                best = std::min(best, segmentDistance2(double(i) * cell_, double(j) * cell_, a, b));
            }
    }
    for (double& w : d2)
        w = profile(std::sqrt(w), r, edit.falloff);
    return d2;
}

// The mean ground height over the (2 half + 1)^2 nodes around each node of `box`: a box filter run
// along x, then along z, with running sums.
std::vector<double> TerrainField::means(const Box& box, int half) const
{
    const Box wide{box.i0 - half, box.i1 + half, box.j0 - half, box.j1 + half};
    const int64_t w = wide.width();
    std::vector<double> rows(size_t(box.width() * wide.depth())); // x-filtered, rows of the wide box
    std::vector<double> line(static_cast<size_t>(w));
    for (int64_t j = wide.j0; j <= wide.j1; ++j) {
        for (int64_t i = wide.i0; i <= wide.i1; ++i)
            line[size_t(i - wide.i0)] = groundAt(i, j);
        double sum = 0;
        for (int64_t k = 0; k < 2 * half; ++k)
            sum += line[size_t(k)];
        for (int64_t k = 0; k < box.width(); ++k) {
            sum += line[size_t(k + 2 * half)];
            rows[size_t((j - wide.j0) * box.width() + k)] = sum;
            sum -= line[size_t(k)];
        }
    }
    const double count = double(2 * half + 1) * double(2 * half + 1);
    std::vector<double> out(box.size());
    for (int64_t k = 0; k < box.width(); ++k) {
        double sum = 0;
        for (int64_t m = 0; m < 2 * half; ++m)
            sum += rows[size_t(m * box.width() + k)];
        for (int64_t m = 0; m < box.depth(); ++m) {
            sum += rows[size_t((m + 2 * half) * box.width() + k)];
            out[size_t(m * box.width() + k)] = sum / count;
            sum -= rows[size_t(m * box.width() + k)];
        }
    }
    return out;
}

TerrainField::Box TerrainField::footprint(const TerrainEdit& edit) const
{
    double minX = edit.path[0][0], maxX = minX, minZ = edit.path[0][1], maxZ = minZ;
    for (const Vec2& p : edit.path) {
        minX = std::min(minX, p[0]), maxX = std::max(maxX, p[0]);
        minZ = std::min(minZ, p[1]), maxZ = std::max(maxZ, p[1]);
    }
    // Clamped to just beyond the grid before conversion, so a stroke far off the terrain gives an
    // empty box instead of an overflow.
    auto index = [](double v, int64_t lo, int64_t hi) { return int64_t(std::clamp(v, double(lo - 1), double(hi + 1))); };
    const double r = edit.radius;
    const Box& g = grid_;
    return {std::max(g.i0, index(std::ceil((minX - r) / cell_), g.i0, g.i1)),
            std::min(g.i1, index(std::floor((maxX + r) / cell_), g.i0, g.i1)),
            std::max(g.j0, index(std::ceil((minZ - r) / cell_), g.j0, g.j1)),
            std::min(g.j1, index(std::floor((maxZ + r) / cell_), g.j0, g.j1))};
}

void TerrainField::apply(const TerrainEdit& edit)
{
    const Box box = footprint(edit);
    if (box.empty())
        return;
    const double r = edit.radius;
    const std::vector<double> w = weights(edit, box);
    // What smooth and flatten move toward, from the ground before this edit.
    std::vector<double> mean;
    if (edit.kind == TerrainEditKind::Smooth)
        mean = means(box, int(std::clamp(std::lround(0.5 * r / cell_), 1l, long(kMaxSmoothHalf))));
    double flat = 0;
    if (edit.kind == TerrainEditKind::Flatten)
        flat = double(height(float(edit.path[0][0]), float(edit.path[0][1])));
    for (int64_t j = box.j0; j <= box.j1; ++j)
        for (int64_t i = box.i0; i <= box.i1; ++i) {
            const size_t k = size_t((j - box.j0) * box.width() + (i - box.i0));
            if (w[k] == 0.0)
                continue;
            const size_t n = stored_.slot(i, j);
            // Raise and lower add to the change; smooth and flatten blend the node's ground toward a
            // target by a = strength * w, so the noise's share shrinks by (1 - a) with the change.
            if (edit.kind == TerrainEditKind::Raise || edit.kind == TerrainEditKind::Lower) {
                double sign = edit.kind == TerrainEditKind::Raise ? 1.0 : -1.0;
                change_[n] = float(double(change_[n]) + sign * edit.strength * w[k]);
                continue;
            }
            const double a = edit.strength * w[k];
            const double target = edit.kind == TerrainEditKind::Smooth ? mean[k] : flat;
            keep_[n] = float((1.0 - a) * double(keep_[n]));
            change_[n] = float((1.0 - a) * double(change_[n]) + a * target);
        }
}

std::shared_ptr<const TerrainField> terrainField(const Terrain& terrain, uint64_t seed)
{
    struct Entry {
        Terrain terrain;
        uint64_t seed;
        std::shared_ptr<const TerrainField> field;
    };
    if (terrain.edits.empty())
        return std::make_shared<const TerrainField>(terrain, seed); // the noise alone: nothing to build
    static std::mutex mutex;
    static std::vector<Entry> cache; // most recently used last
    std::lock_guard lock(mutex);
    for (size_t k = 0; k < cache.size(); ++k)
        if (cache[k].seed == seed && cache[k].terrain == terrain) {
            std::rotate(cache.begin() + std::ptrdiff_t(k), cache.begin() + std::ptrdiff_t(k) + 1, cache.end());
            return cache.back().field;
        }
    // Built under the lock: a caller asking for the same terrain meanwhile wants this very field.
    auto field = std::make_shared<const TerrainField>(terrain, seed);
    if (cache.size() == kCacheEntries)
        cache.erase(cache.begin());
    cache.push_back({terrain, seed, field});
    return field;
}

std::shared_ptr<const TerrainField> terrainField(const Scene& scene)
{
    return terrainField(scene.terrain, terrainSeed(scene));
}

} // namespace scene
