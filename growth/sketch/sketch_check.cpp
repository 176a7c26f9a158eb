#include "sketch_check.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace sketch {
namespace {

bool finite(glm::dvec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

std::string outlineProblem(const Outline& o)
{
    if (o.left.size() != o.right.size())
        return "the left and right outlines have " + std::to_string(o.left.size()) + " and " +
               std::to_string(o.right.size()) + " samples (they must be paired)";
    if (o.left.size() < size_t(kMinSamples) || o.left.size() > size_t(kMaxSamples))
        return "an outline has " + std::to_string(o.left.size()) + " samples (2 to 256)";
    for (const auto* side : {&o.left, &o.right})
        for (glm::dvec3 p : *side)
            if (!finite(p) || std::fabs(p.x) > kMaxCoordinate || std::fabs(p.y) > kMaxCoordinate ||
                std::fabs(p.z) > kMaxCoordinate)
                return "an outline point is not finite or lies beyond 1000 m of the tree's base";
    return {};
}

} // namespace

SketchProblem checkCamera(const SketchCamera& c)
{
    if (!finite(c.position) || !finite(c.target))
        return {"/position", "the camera's position and target must be finite"};
    glm::dvec3 d = c.target - c.position;
    double len = glm::length(d);
    if (!(len > 1e-9))
        return {"/target", "the camera's target must differ from its position"};
    if (std::fabs(d.y) / len > 0.999999)
        return {"/target", "the camera looks straight up or down (its up direction is undefined)"};
    if (!(c.fovY > 1 && c.fovY < 179))
        return {"/fovY", "the field of view must lie in (1, 179) degrees"};
    if (c.width < 16 || c.width > 16384 || c.height < 16 || c.height > 16384)
        return {"/width", "the image size must lie in [16, 16384] pixels"};
    return {};
}

SketchProblem checkSketch(const SketchTree& t, const SketchTree* before)
{
    const std::vector<int> index = indexById(t);
    const std::vector<int> earlier = before ? indexById(*before) : std::vector<int>{};
    auto checked = [&](const SketchBranch& b) {
        return b.id < earlier.size() && earlier[b.id] >= 0 && before->branches[size_t(earlier[b.id])].shape == b.shape;
    };
    if (t.view)
        if (SketchProblem p = checkCamera(*t.view); !p.ok())
            return {"/view" + p.pointer, p.reason};
    if (t.branches.size() > kMaxBranches)
        return {"/branches", "a sketched tree has at most 100000 branches"};
    for (size_t i = 0; i < t.branches.size(); ++i) {
        const SketchBranch& b = t.branches[i];
        const std::string at = "/branches/" + std::to_string(i);
        if (i > 0 && b.id <= t.branches[i - 1].id)
            return {at + "/id", "branch ids must increase through the list"};
        if (b.id >= t.nextId)
            return {at + "/id", "a branch id must be below nextId"};
        if ((i == 0) != (b.parent == kNoParent))
            return {at + "/parent", i == 0 ? "the first branch is the trunk: it has no parent"
                                           : "every branch but the first needs a parent"};
        if (i > 0 && (b.parent >= b.id || index[b.parent] < 0))
            return {at + "/parent", "names no earlier branch"};
        if (!(b.position >= 0 && b.position <= 1))
            return {at + "/position", "must lie in [0, 1]"};
        if (!b.shape)
            return {at, "has no outlines"};
        if (b.kind == BranchKind::Predicted && i > 0 && t.branches[size_t(index[b.parent])].kind == BranchKind::Predicted)
            return {at + "/kind", "a prediction grows on an ordinary branch"};
        if (checked(b))
            continue;
        if (std::string e = outlineProblem(b.shape->outline); !e.empty())
            return {at + "/left", e};
        if (b.shape->drawn)
            if (std::string e = outlineProblem(*b.shape->drawn); !e.empty())
                return {at + "/drawn/left", e};
    }
    if (t.prediction.branch != kNoParent && findBranch(t, t.prediction.branch) < 0)
        return {"/prediction/branch", "names no branch of this tree"};
    if (t.leaves) {
        const SketchLeaves& l = *t.leaves;
        if (!(l.color.x >= 0 && l.color.x <= 1 && l.color.y >= 0 && l.color.y <= 1 && l.color.z >= 0 && l.color.z <= 1))
            return {"/leaves/color", "each component must lie in [0, 1]"};
        if (!(l.size > 0 && l.size <= 5))
            return {"/leaves/size", "must lie in (0, 5] metres"};
        if (l.perBranch < 0 || l.perBranch > 256)
            return {"/leaves/perBranch", "must lie in [0, 256]"};
        if (!l.blade.empty()) {
            if (l.blade.size() != size_t(kBladeStations))
                return {"/leaves/blade", "must hold " + std::to_string(kBladeStations) + " half-widths"};
            bool any = false;
            for (size_t i = 0; i < l.blade.size(); ++i) {
                if (!(l.blade[i] >= 0 && l.blade[i] <= kBladeMaxHalfWidth))
                    return {"/leaves/blade/" + std::to_string(i), "must lie in [0, 0.37]"};
                any = any || l.blade[i] > 0;
            }
            if (!any)
                return {"/leaves/blade", "must not be all 0"};
        }
    }
    return {};
}

} // namespace sketch
