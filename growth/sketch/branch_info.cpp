#include "branch_info.h"

#include "branch_axis.h"
#include "sketch_camera.h"
#include "spread.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace sketch {
namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

double azimuthAround(const Axis& parent, double t, const Axis& child)
{
    Frame f = frameAt(parent, t);
    glm::dvec3 d = baseDirection(child);
    return std::atan2(glm::dot(d, f.basis[2]), glm::dot(d, f.basis[1])) * kDegrees;
}

void fill(BranchInfo& info, const Axis& axis, const Axis* parent)
{
    info.length = axis.length();
    info.baseRadius = axis.radius.empty() ? 0.0 : axis.radius[0];
    info.baseDirection = baseDirection(axis);
    if (parent)
        info.azimuth = azimuthAround(*parent, info.position, axis);
}

} // namespace

std::vector<BranchInfo> describeSketch(const SketchTree& tree)
{
    std::vector<BranchInfo> out(tree.branches.size());
    std::vector<Axis> axes(tree.branches.size());
    std::optional<CameraModel> view;
    if (tree.view)
        view.emplace(*tree.view);
    for (size_t i = 0; i < tree.branches.size(); ++i) {
        const SketchBranch& b = tree.branches[i];
        axes[i] = axisOf(b.shape->outline);
        BranchInfo& info = out[i];
        info.id = b.id;
        info.kind = kindName(b.kind);
        info.position = b.position;
        int p = b.parent == kNoParent ? -1 : findBranch(tree, b.parent);
        info.parent = p >= 0 ? int64_t(b.parent) : -1;
        fill(info, axes[i], p >= 0 ? &axes[size_t(p)] : nullptr);
        if (p >= 0) {
            out[size_t(p)].children++;
            if (view)
                info.sightAzimuth = sightAzimuth(axes[size_t(p)], b.position, axes[i], *view);
        }
        if (b.shape->drawn)
            info.drawnLength = axisOf(*b.shape->drawn).length();
    }
    return out;
}

std::vector<BranchInfo> describeSkeleton(const growth::Skeleton& sk)
{
    std::vector<BranchInfo> out;
    std::vector<Axis> axes(sk.branches.size());
    for (size_t i = 0; i < sk.branches.size(); ++i) {
        const growth::Branch& b = sk.branches[i];
        Axis& a = axes[i];
        for (const growth::Node* n = sk.begin(b); n != sk.end(b); ++n) {
            a.points.push_back(glm::dvec3(n->position));
            a.radius.push_back(n->radius);
            a.arc.push_back(a.points.size() == 1 ? 0.0 : a.arc.back() + glm::length(a.points.back() - a.points[a.points.size() - 2]));
        }
    }
    for (size_t i = 0; i < sk.branches.size(); ++i) {
        const growth::Branch& b = sk.branches[i];
        if (!growth::hasSegment(b))
            continue;
        BranchInfo info;
        info.id = uint32_t(i);
        info.kind = "grown";
        info.parent = b.parent;
        const Axis* parent = b.parent >= 0 ? &axes[size_t(b.parent)] : nullptr;
        info.position = parent && parent->length() > 0 ? std::fmin(1.0, b.attachArc / parent->length()) : 0.0;
        fill(info, axes[i], parent);
        info.children = b.childCount;
        out.push_back(info);
    }
    return out;
}

} // namespace sketch
