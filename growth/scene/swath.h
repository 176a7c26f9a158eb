// Private to sylva_scene: the ground a brush stroke covers, the union of discs of its radius centred on
// its polyline, held as the grid cells it touches so that darts, membership and distances stay
// proportional to the swath's size, never to the terrain's.
#pragma once

#include "scene.h"

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace scene::detail {

// Most path length over radius a stroke may have: it bounds the cells (about 32 per radius of length).
inline constexpr double kMaxStrokeLengthInRadii = 10000;

// The path's length divided by the radius (what kMaxStrokeLengthInRadii bounds).
double lengthInRadii(const std::vector<Vec2>& path, double radius);

class Swath {
public:
    // Requires 1 or more points, radius > 0 and lengthInRadii(path, radius) <= kMaxStrokeLengthInRadii.
    Swath(const std::vector<Vec2>& path, double radius);

    double radius() const { return radius_; }
    // Side of the square cells: a quarter of the radius. Cell (i, j) spans [i c, (i + 1) c) x [j c, (j + 1) c).
    double cellSize() const { return cell_; }
    // Every cell that may hold a point of the swath (a superset: the cells whose centre lies within
    // radius + half a diagonal of the path), sorted by (j, i).
    const std::vector<std::array<int64_t, 2>>& cells() const { return cells_; }

    // Distance from (x, z) to the path where it is at most the radius, else +infinity.
    double distance(double x, double z) const;
    bool contains(double x, double z) const { return distance(x, z) <= radius_; }

    // The rectangle [lo, hi] that holds the swath.
    Vec2 lo() const { return lo_; }
    Vec2 hi() const { return hi_; }

private:
    std::vector<Vec2> path_;
    double radius_ = 0;
    double cell_ = 0;
    Vec2 lo_{}, hi_{};
    std::vector<std::array<int64_t, 2>> cells_;
    std::vector<uint32_t> first_;    // cells_[c]'s segments: segments_[first_[c] .. first_[c + 1])
    std::vector<uint32_t> segments_; // segment s joins path_[s] and path_[s + 1] (s = 0 alone for one point)
};

} // namespace scene::detail
