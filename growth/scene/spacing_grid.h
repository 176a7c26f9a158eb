// Private to sylva_scene: points kept at a minimum distance from each other, in buckets over a
// rectangle (as scatter.cpp's grid), for the darts of paint strokes and of scatters with placement
// rules. Cells grow until there are about 4 per expected point, so memory stays O(points) whatever the
// rectangle; a point outside the rectangle goes to the nearest edge cell, which keeps every answer exact.
#pragma once

#include "scene.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace scene::detail {

class SpacingGrid {
public:
    // `lo`, `hi`: the rectangle; `minDistance` > 0; `expected`: about how many points it will hold.
    SpacingGrid(Vec2 lo, Vec2 hi, double minDistance, size_t expected) : lo_(lo), r2_(minDistance * minDistance)
    {
        const double sx = std::max(hi[0] - lo[0], 1e-9), sz = std::max(hi[1] - lo[1], 1e-9);
        cell_ = std::max(minDistance / std::sqrt(2.0), std::sqrt(sx * sz / (4.0 * double(expected) + 16.0)));
        nx_ = int64_t(std::max(1.0, std::ceil(sx / cell_)));
        nz_ = int64_t(std::max(1.0, std::ceil(sz / cell_)));
        reach_ = int64_t(std::ceil(minDistance / cell_));
        head_.assign(size_t(nx_ * nz_), -1);
    }

    // True when no point lies closer than minDistance to (x, z).
    bool clear(double x, double z) const
    {
        const int64_t cx = cellX(x), cz = cellZ(z);
        for (int64_t j = std::max<int64_t>(0, cz - reach_); j <= std::min(nz_ - 1, cz + reach_); ++j)
            for (int64_t i = std::max<int64_t>(0, cx - reach_); i <= std::min(nx_ - 1, cx + reach_); ++i)
                for (int32_t p = head_[size_t(j * nx_ + i)]; p >= 0; p = next_[size_t(p)]) {
                    const double dx = points_[size_t(p)][0] - x, dz = points_[size_t(p)][1] - z;
                    if (dx * dx + dz * dz < r2_)
                        return false;
                }
        return true;
    }

    void add(double x, double z)
    {
        const size_t c = size_t(cellZ(z) * nx_ + cellX(x));
        next_.push_back(head_[c]);
        head_[c] = int32_t(points_.size());
        points_.push_back({x, z});
    }

private:
    int64_t cellX(double x) const { return int64_t(std::clamp(std::floor((x - lo_[0]) / cell_), 0.0, double(nx_ - 1))); }
    int64_t cellZ(double z) const { return int64_t(std::clamp(std::floor((z - lo_[1]) / cell_), 0.0, double(nz_ - 1))); }

    Vec2 lo_;
    double r2_ = 0, cell_ = 1;
    int64_t nx_ = 1, nz_ = 1, reach_ = 1;
    std::vector<int32_t> head_, next_;
    std::vector<Vec2> points_;
};

} // namespace scene::detail
