#include "tree_spec.h"

#include "sketch/sketch_tree.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace growth {

namespace {
bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
} // namespace

const char* validateSpec(const TreeSpec& spec)
{
    // A sketched tree may have volumes; its seed branches (sketch::hostSeeds) go with them.
    if (!spec.seeds.empty() && (!spec.sketch || spec.volumes.empty()))
        return "seed branches belong to a sketched tree with volumes";
    for (size_t i = 0; i < spec.seeds.size(); ++i) {
        const SeedBranch& s = spec.seeds[i];
        if (s.nodes.empty() || s.nodes.size() > 65535 || (s.volume >= 0 && s.nodes.size() < 2))
            return "a seed branch needs 1 to 65535 nodes (a host at least 2)";
        if (s.parent < -1 || s.parent >= int(i))
            return "a seed branch's parent must be an earlier seed branch";
        if (s.volume < -1 || s.volume >= int(spec.volumes.size()))
            return "a seed branch names no volume";
    }
    if (spec.sketch && spec.volumes.empty())
        return nullptr;
    if (spec.volumes.empty())
        return "a tree needs at least one volume";
    if (spec.volumes.size() > 4096)
        return "a tree has more than 4096 volumes";
    if (spec.branchBudget < 1)
        return "the branch budget must be at least 1";
    if (!finite(spec.lightDirection) || std::fabs(glm::length(spec.lightDirection) - 1.0f) > 1e-3f)
        return "the light direction must be a unit vector";
    std::vector<int> stackedChildren(spec.volumes.size(), 0);
    for (size_t i = 0; i < spec.volumes.size(); ++i) {
        const Volume& v = spec.volumes[i];
        if (!finite(v.cb) || !finite(v.ct) || !std::isfinite(v.wb) || !std::isfinite(v.wt))
            return "a volume has a non-finite coordinate or width";
        if (v.wb < 0 || v.wt < 0 || v.height <= 0 || !std::isfinite(v.height))
            return "a volume has a negative width or no height";
        const VolumeParams& p = v.params;
        if (p.firstBuds.min < 0 || p.firstBuds.min > p.firstBuds.max || p.secondBuds.min < 0 ||
            p.secondBuds.min > p.secondBuds.max)
            return "a bud-count range is empty or negative";
        if (p.maxLevel < 1 || p.maxLevel > 4)
            return "maxLevel must be in [1, 4]";
        if (!(p.forceA0 > 0))
            return "the force weight a0 must be positive";
        if (i == 0) {
            if (v.parent != -1 || v.kind != VolumeKind::Stacked)
                return "volume 0 must be the stacked root with no parent";
            continue;
        }
        if (v.parent < 0 || size_t(v.parent) >= i)
            return "a volume's parent must be an earlier volume";
        if (v.kind == VolumeKind::Stacked && ++stackedChildren[size_t(v.parent)] > 1)
            return "a volume carries more than one stacked volume";
    }
    return nullptr;
}

} // namespace growth

namespace growth {

bool sameSpec(const TreeSpec& a, const TreeSpec& b)
{
    if (a.volumes != b.volumes || a.seed != b.seed || a.lightDirection != b.lightDirection ||
        a.branchBudget != b.branchBudget || a.seeds != b.seeds || bool(a.sketch) != bool(b.sketch))
        return false;
    return !a.sketch || a.sketch == b.sketch || *a.sketch == *b.sketch;
}

} // namespace growth
