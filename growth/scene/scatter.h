// Poisson-disk sampling by seeded dart throwing over a grid (Cook 1986; Bridson 2007's background grid).
//
// Points are drawn uniformly in the rectangle and kept when no kept point lies closer than minDistance.
// The grid holds kept points in buckets, so each try looks at a few cells and memory stays O(count)
// whatever the area. Throwing stops after `count` points or `maxAttempts` tries, so the result is a
// deterministic function of the options (no clocks, no threads). Random dart throwing saturates near a
// coverage of 0.55, well below the hexagonal packing the loader checks against: a request that
// cannot be met returns fewer than `count` points.
#pragma once

#include "scene.h"

#include <cstdint>
#include <vector>

namespace scene {

struct PoissonOptions {
    Vec2 center = {0, 0};      // rectangle centre, metres
    Vec2 size = {100, 100};    // rectangle extent along x and z, metres, > 0
    double minDistance = 1;    // metres, > 0
    int count = 0;             // points wanted, >= 0
    uint64_t seed = 1;
    int64_t maxAttempts = -1;  // tries in all; negative: 100 * count + 1000
};

// Kept points in the order they were accepted; every point lies in [center - size/2, center + size/2)
// and every pair is at least minDistance apart. size() < count when the tries ran out.
std::vector<Vec2> poissonDisk(const PoissonOptions& options);

} // namespace scene
