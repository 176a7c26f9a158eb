// Small hand-made tree specs shared by the growth tests and the growth benchmarks.
#pragma once

#include "growth/tree_spec.h"
#include "growth/two_line.h"

namespace growth::testing {

// One upright frustum, 10 m tall, 8 m wide at the bottom and 3 m at the top.
inline TreeSpec oneVolumeTree(uint64_t seed = 7)
{
    TreeSpec spec;
    spec.seed = seed;
    spec.volumes.push_back(makeVolume({0, 0, 0}, {0, 10, 0}, 8, 3));
    return spec;
}

// Two stacked volumes, the upper one drawn leaning to -x, its top centre at upperTop.
inline TreeSpec twoVolumeTree(uint64_t seed = 7, glm::vec3 upperTop = {-1.5f, 11, 0})
{
    TreeSpec spec;
    spec.seed = seed;
    spec.volumes.push_back(makeVolume({0, 0, 0}, {0, 5, 0}, 7, 6));
    Volume upper = makeVolume({0, 5, 0}, upperTop, 6, 2);
    upper.parent = 0;
    stackOn(upper, spec.volumes[0]);
    spec.volumes.push_back(upper);
    return spec;
}

// An independent volume growing from the root volume's trunk at `attach`.
inline Volume independentVolume(glm::vec3 cb, glm::vec3 ct, float wb, float wt, glm::vec3 attach)
{
    Volume v = makeVolume(cb, ct, wb, wt);
    v.kind = VolumeKind::Independent;
    v.parent = 0;
    v.attach = attach;
    return v;
}

// The one-volume tree with an independent volume leaning to +x from the trunk at 4 m.
inline TreeSpec independentTree(uint64_t seed = 7)
{
    TreeSpec spec = oneVolumeTree(seed);
    Volume side = independentVolume({0.3f, 4, 0}, {4, 6.5f, 0}, 1.0f, 3.5f, {0, 4, 0});
    side.params.firstBuds = {5, 5};
    spec.volumes.push_back(side);
    return spec;
}

} // namespace growth::testing
