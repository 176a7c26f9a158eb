#include "leaf_shape.h"

#include "sketch_tree.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace sketch {

namespace {
constexpr double kBladeLengthOnCard = 0.97 - 0.12; // the blade's span of the card's height
} // namespace

std::optional<std::vector<double>> bladeProfile(std::span<const glm::dvec2> polygon)
{
    const size_t n = polygon.size();
    if (n < 3)
        return std::nullopt;
    for (const glm::dvec2& p : polygon)
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
            return std::nullopt;

    // The principal axis of the outline: its points weighted by the lengths of the edges around them.
    glm::dvec2 mean(0);
    double total = 0;
    std::vector<double> weight(n);
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec2 &prev = polygon[(i + n - 1) % n], &next = polygon[(i + 1) % n];
        weight[i] = 0.5 * (glm::length(polygon[i] - prev) + glm::length(next - polygon[i]));
        mean += weight[i] * polygon[i];
        total += weight[i];
    }
    if (!(total > 0))
        return std::nullopt;
    mean /= total;
    double xx = 0, xy = 0, yy = 0;
    for (size_t i = 0; i < n; ++i) {
        glm::dvec2 d = polygon[i] - mean;
        xx += weight[i] * d.x * d.x;
        xy += weight[i] * d.x * d.y;
        yy += weight[i] * d.y * d.y;
    }
    // The major eigenvector of [[xx, xy], [xy, yy]].
    double angle = 0.5 * std::atan2(2 * xy, xx - yy);
    glm::dvec2 axis(std::cos(angle), std::sin(angle));
    glm::dvec2 across(-axis.y, axis.x);

    double lo = INFINITY, hi = -INFINITY;
    for (const glm::dvec2& p : polygon) {
        double t = glm::dot(p - mean, axis);
        lo = std::min(lo, t);
        hi = std::max(hi, t);
    }
    const double length = hi - lo;
    if (!(length > 0))
        return std::nullopt;
    // The stalk is the end nearer the first point: flip the axis so it is at `lo`.
    double first = glm::dot(polygon[0] - mean, axis);
    if (hi - first < first - lo) {
        axis = -axis;
        across = -across;
        std::swap(lo, hi);
        lo = -lo;
        hi = -hi;
    }

    std::vector<double> blade(kBladeStations, 0.0);
    double widest = 0;
    for (int i = 0; i < kBladeStations; ++i) {
        const double t = lo + length * (double(i) + 0.5) / kBladeStations;
        double left = -INFINITY, right = INFINITY;
        for (size_t k = 0; k < n; ++k) {
            const glm::dvec2 &a = polygon[k], &b = polygon[(k + 1) % n];
            double ta = glm::dot(a - mean, axis), tb = glm::dot(b - mean, axis);
            if ((ta < t) == (tb < t))
                continue; // the edge does not cross the station (half-open, so a vertex counts once)
            double f = (t - ta) / (tb - ta);
            double u = glm::dot(a + f * (b - a) - mean, across);
            left = std::max(left, u);
            right = std::min(right, u);
        }
        if (left > right) {
            double halfWidth = 0.5 * (left - right) / length * kBladeLengthOnCard;
            blade[size_t(i)] = std::min(halfWidth, kBladeMaxHalfWidth);
            widest = std::max(widest, blade[size_t(i)]);
        }
    }
    if (!(widest > 0))
        return std::nullopt;
    return blade;
}

} // namespace sketch
