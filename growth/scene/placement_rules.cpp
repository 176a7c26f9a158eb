#include "placement_rules.h"

#include "terrain.h"

#include <algorithm>
#include <cmath>

namespace scene {
namespace {

double height(const Scene& scene, double x, double z) { return double(terrainHeight(scene, float(x), float(z))); }

// 1 well inside [min, max], fading to 0 at either end over `edge` times the width; 0 outside.
double rangeAcceptance(const Range& r, double value, double edge)
{
    if (!(value >= r.min && value <= r.max))
        return 0;
    const double fade = edge * (r.max - r.min);
    if (!(fade > 0))
        return 1;
    return std::clamp(std::min(value - r.min, r.max - value) / fade, 0.0, 1.0);
}

} // namespace

bool hasPlacementRules(const Species& species)
{
    const std::optional<Placement>& p = species.placement;
    return p && (p->altitude || p->slope || p->moisture != 0 || p->clustering > 0);
}

double groundSlope(const Scene& scene, double x, double z)
{
    constexpr double e = 0.5;
    const double gx = (height(scene, x + e, z) - height(scene, x - e, z)) / (2 * e);
    const double gz = (height(scene, x, z + e) - height(scene, x, z - e)) / (2 * e);
    return std::atan(std::sqrt(gx * gx + gz * gz)) * (180.0 / 3.14159265358979323846);
}

double groundWetness(const Scene& scene, double x, double z)
{
    const double d = std::max(2.0, scene.terrain.featureSize / 4);
    const double around = 0.25 * (height(scene, x + d, z) + height(scene, x - d, z) + height(scene, x, z + d) +
                                  height(scene, x, z - d));
    return std::tanh((around - height(scene, x, z)) / (0.05 * d));
}

double placementAcceptance(const Scene& scene, const Placement& p, double x, double z)
{
    double keep = 1;
    if (p.altitude)
        keep *= rangeAcceptance(*p.altitude, height(scene, x, z), p.softEdge);
    if (keep > 0 && p.slope)
        keep *= rangeAcceptance(*p.slope, groundSlope(scene, x, z), p.softEdge);
    if (keep > 0 && p.moisture != 0) {
        const double m = p.moisture;
        const double w = groundWetness(scene, x, z);
        keep *= (1 - std::abs(m)) + std::abs(m) * 0.5 * (1 + (m > 0 ? w : -w));
    }
    return keep;
}

} // namespace scene
