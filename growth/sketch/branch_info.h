// Every branch of a tree as `sylva inspect` reports it (and the tests read it): sketched trees from
// their sketch, grown trees from their skeleton, measured the same way (branch_axis.h).
#pragma once

#include "sketch_tree.h"

#include "growth/skeleton.h"

#include <optional>
#include <vector>

namespace sketch {

struct BranchInfo {
    uint32_t id = 0;
    int64_t parent = -1;            // the parent's id, -1 for a trunk
    const char* kind = "sketched";  // "sketched", "predicted", "picked" or "grown"
    double position = 0;            // normalized arc length on the parent
    double length = 0;              // metres along the axis
    double baseRadius = 0;          // metres
    glm::dvec3 baseDirection{0, 1, 0};
    double azimuth = 0;             // degrees around the parent, from its frame's normal (frameAt), (-180, 180]
    std::optional<double> sightAzimuth; // sketched trees with a first view: spread.h's angle, [0, 180]
    std::optional<double> drawnLength;  // branches drawn before the spread: their length as drawn
    size_t children = 0;
};

std::vector<BranchInfo> describeSketch(const SketchTree& tree);
std::vector<BranchInfo> describeSkeleton(const growth::Skeleton& skeleton);

} // namespace sketch
