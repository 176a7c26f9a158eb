#include "swath.h"

#include <algorithm>
#include <cmath>

namespace scene::detail {
namespace {

double segmentDistance(const Vec2& a, const Vec2& b, double x, double z)
{
    const double dx = b[0] - a[0], dz = b[1] - a[1];
    const double len2 = dx * dx + dz * dz;
    double t = len2 > 0 ? ((x - a[0]) * dx + (z - a[1]) * dz) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const double px = a[0] + t * dx - x, pz = a[1] + t * dz - z;
    return std::sqrt(px * px + pz * pz);
}

} // namespace

double lengthInRadii(const std::vector<Vec2>& path, double radius)
{
    double length = 0;
    for (size_t i = 1; i < path.size(); ++i)
        length += std::hypot(path[i][0] - path[i - 1][0], path[i][1] - path[i - 1][1]);
    return length / radius;
}

Swath::Swath(const std::vector<Vec2>& path, double radius) : path_(path), radius_(radius), cell_(radius / 4)
{
    lo_ = hi_ = path_[0];
    for (const Vec2& p : path_)
        for (int a = 0; a < 2; ++a) {
            lo_[size_t(a)] = std::min(lo_[size_t(a)], p[size_t(a)]);
            hi_[size_t(a)] = std::max(hi_[size_t(a)], p[size_t(a)]);
        }
    for (int a = 0; a < 2; ++a) {
        lo_[size_t(a)] -= radius_;
        hi_[size_t(a)] += radius_;
    }
    // (cell, segment) pairs: each segment walked in pieces no longer than the radius, so the cells
    // looked at stay about 15 x 15 per piece however the segment runs.
    const double reach = radius_ + cell_ * std::sqrt(0.5);
    std::vector<std::array<int64_t, 3>> pairs; // j, i, segment
    const size_t segmentCount = std::max<size_t>(1, path_.size() - 1);
    for (size_t s = 0; s < segmentCount; ++s) {
        const Vec2& a = path_[s];
        const Vec2& b = path_[std::min(s + 1, path_.size() - 1)];
        const int pieces = std::max(1, int(std::ceil(std::hypot(b[0] - a[0], b[1] - a[1]) / radius_)));
        for (int p = 0; p < pieces; ++p) {
            const double t0 = double(p) / pieces, t1 = double(p + 1) / pieces;
            const double x0 = std::min(a[0] + t0 * (b[0] - a[0]), a[0] + t1 * (b[0] - a[0])) - reach;
            const double x1 = std::max(a[0] + t0 * (b[0] - a[0]), a[0] + t1 * (b[0] - a[0])) + reach;
            const double z0 = std::min(a[1] + t0 * (b[1] - a[1]), a[1] + t1 * (b[1] - a[1])) - reach;
            const double z1 = std::max(a[1] + t0 * (b[1] - a[1]), a[1] + t1 * (b[1] - a[1])) + reach;
            for (auto j = int64_t(std::floor(z0 / cell_)); j <= int64_t(std::floor(z1 / cell_)); ++j)
                for (auto i = int64_t(std::floor(x0 / cell_)); i <= int64_t(std::floor(x1 / cell_)); ++i)
                    if (segmentDistance(a, b, (double(i) + 0.5) * cell_, (double(j) + 0.5) * cell_) <= reach)
                        pairs.push_back({j, i, int64_t(s)});
        }
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    for (const auto& [j, i, s] : pairs) {
        if (cells_.empty() || cells_.back() != std::array<int64_t, 2>{i, j}) {
            cells_.push_back({i, j});
            first_.push_back(uint32_t(segments_.size()));
        }
        segments_.push_back(uint32_t(s));
    }
    first_.push_back(uint32_t(segments_.size()));
}

double Swath::distance(double x, double z) const
{
    constexpr double kFar = std::numeric_limits<double>::infinity();
    if (!(x >= lo_[0] && x <= hi_[0] && z >= lo_[1] && z <= hi_[1]))
        return kFar;
    const std::array<int64_t, 2> key{int64_t(std::floor(x / cell_)), int64_t(std::floor(z / cell_))};
    auto it = std::lower_bound(cells_.begin(), cells_.end(), key, [](const auto& a, const auto& b) {
        return a[1] != b[1] ? a[1] < b[1] : a[0] < b[0];
    });
    if (it == cells_.end() || *it != key)
        return kFar;
    const size_t c = size_t(it - cells_.begin());
    double best = kFar;
    for (uint32_t k = first_[c]; k < first_[c + 1]; ++k) {
        const uint32_t s = segments_[k];
        best = std::min(best, segmentDistance(path_[s], path_[std::min<size_t>(s + 1, path_.size() - 1)], x, z));
    }
    return best <= radius_ ? best : kFar;
}

} // namespace scene::detail
