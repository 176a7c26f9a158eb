#include "scatter.h"

#include "growth/rng.h"

#include <algorithm>
#include <cmath>

namespace scene {
namespace {

double uniform01(growth::Pcg32& rng) { return double(rng.next()) * (1.0 / 4294967296.0); }

} // namespace

std::vector<Vec2> poissonDisk(const PoissonOptions& o)
{
    std::vector<Vec2> points;
    if (o.count <= 0 || !(o.minDistance > 0) || !(o.size[0] > 0) || !(o.size[1] > 0))
        return points;
    points.reserve(size_t(o.count));

    // Cells of side r / sqrt(2) hold at most one point; a huge area with few points would need too
    // many of them, so cells grow (and hold buckets) until there are about 4 per wanted point.
    const double r = o.minDistance;
    const double area = o.size[0] * o.size[1];
    const double cell = std::max(r / std::sqrt(2.0), std::sqrt(area / (4.0 * o.count + 16.0)));
    const auto nx = int64_t(std::max(1.0, std::ceil(o.size[0] / cell)));
    const auto nz = int64_t(std::max(1.0, std::ceil(o.size[1] / cell)));
    const auto reach = int64_t(std::ceil(r / cell));
    std::vector<int32_t> head(size_t(nx * nz), -1);
    std::vector<int32_t> next;
    next.reserve(size_t(o.count));

    const double x0 = o.center[0] - 0.5 * o.size[0];
    const double z0 = o.center[1] - 0.5 * o.size[1];
    const double r2 = r * r;
    const int64_t attempts = o.maxAttempts >= 0 ? o.maxAttempts : 100 * int64_t(o.count) + 1000;
    growth::Pcg32 rng(o.seed);
    for (int64_t a = 0; a < attempts && int64_t(points.size()) < o.count; ++a) {
        double u = uniform01(rng);
        double v = uniform01(rng);
        double x = x0 + o.size[0] * u;
        double z = z0 + o.size[1] * v;
        if (x >= x0 + o.size[0] || z >= z0 + o.size[1])
            continue; // rounding reached the open edge
        int64_t cx = std::min(nx - 1, int64_t((x - x0) / cell));
        int64_t cz = std::min(nz - 1, int64_t((z - z0) / cell));
        bool clear = true;
        for (int64_t j = std::max<int64_t>(0, cz - reach); clear && j <= std::min(nz - 1, cz + reach); ++j) {
            for (int64_t i = std::max<int64_t>(0, cx - reach); clear && i <= std::min(nx - 1, cx + reach); ++i) {
                for (int32_t p = head[size_t(j * nx + i)]; p >= 0; p = next[size_t(p)]) {
                    double dx = points[size_t(p)][0] - x;
                    double dz = points[size_t(p)][1] - z;
                    if (dx * dx + dz * dz < r2) {
                        clear = false;
                        break;
                    }
                }
            }
        }
        if (!clear)
            continue;
        size_t c = size_t(cz * nx + cx);
        next.push_back(head[c]);
        head[c] = int32_t(points.size());
        points.push_back({x, z});
    }
    return points;
}

} // namespace scene
