// spreadTree(): children drawn flat in the first view turn around their parents into 3D while the
// first view's picture stays (docs/sketch-model.md, "Spread").
#include "sketch_edit.h"
#include "spread.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace sketch {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The plane a drawn child is carried into: through `anchor`, spanned by the parent's tangent and
// `out` (the child's direction away from the parent).
struct SlotPlane {
    glm::dvec3 anchor, tangent, out, flatOut;
};

// The parent's frame at the attach point as the camera sees it: the tangent, the sight vector made
// perpendicular to it, and their cross product (in the screen plane).
struct SightFrame {
    glm::dvec3 anchor, tangent, sight, side;
};

SightFrame sightFrame(const Axis& parent, double t, const CameraModel& cam)
{
    SightFrame f;
    f.anchor = pointAt(parent, t);
    f.tangent = tangentAt(parent, t);
    glm::dvec3 s = glm::normalize(f.anchor - cam.eye());
    glm::dvec3 perp = s - glm::dot(s, f.tangent) * f.tangent;
    double l = glm::length(perp);
    f.sight = l > 1e-9 ? perp / l : glm::normalize(glm::cross(f.tangent, glm::dvec3(1, 0, 0)));
    f.side = glm::cross(f.tangent, f.sight);
    return f;
}

struct DrawnChild {
    int index;
    double sign;   // +1: on the side of SightFrame::side, -1 the other
    double length; // drawn length
};

// Slot angles (degrees from the sight vector) for one side's children: k * 180 / (n + 1); the longest
// child takes the largest angle (toward the viewer), the shortest the most acute one (to the back).
void assignSlots(std::vector<DrawnChild> side, std::vector<double>& slotOf)
{
    std::stable_sort(side.begin(), side.end(), [](const DrawnChild& a, const DrawnChild& b) { return a.length > b.length; });
    const double step = 180.0 / double(side.size() + 1);
    for (size_t k = 0; k < side.size(); ++k)
        slotOf[size_t(side[k].index)] = 180.0 - step * double(k + 1);
}

// A drawn point carried along its first-view ray onto the slot plane (the thesis rule), then, under
// the bounded rule, pulled back toward the parent's line so it is at most kSpreadStretchLimit times
// as far from it as on the flat plane.
glm::dvec3 spreadPoint(glm::dvec3 p, const SlotPlane& plane, const CameraModel& cam, SpreadRule rule)
{
    Ray ray{cam.eye(), glm::normalize(p - cam.eye())};
    glm::dvec3 hit, flat;
    glm::dvec3 normal = glm::cross(plane.tangent, plane.out);
    glm::dvec3 q0 = p - plane.anchor;
    double along0 = glm::dot(q0, plane.tangent);
    double away0 = glm::length(q0 - along0 * plane.tangent);
    if (!rayPlane(ray, plane.anchor, normal, hit))
        return plane.anchor + along0 * plane.tangent + away0 * plane.out; // a rigid turn instead
    glm::dvec3 q = hit - plane.anchor;
    double along = glm::dot(q, plane.tangent);
    double away = glm::dot(q, plane.out);
    if (rule == SpreadRule::Bounded) {
        glm::dvec3 flatNormal = glm::cross(plane.tangent, plane.flatOut);
        double flatAway = away0;
        if (rayPlane(ray, plane.anchor, flatNormal, flat))
            flatAway = glm::dot(flat - plane.anchor, plane.flatOut);
        away = std::min(away, kSpreadStretchLimit * std::max(flatAway, 0.0));
    }
    return plane.anchor + along * plane.tangent + away * plane.out;
}

Outline spreadOutline(const Outline& drawn, const SlotPlane& plane, const CameraModel& cam, SpreadRule rule)
{
    Outline o;
    for (glm::dvec3 p : drawn.left)
        o.left.push_back(spreadPoint(p, plane, cam, rule));
    for (glm::dvec3 p : drawn.right)
        o.right.push_back(spreadPoint(p, plane, cam, rule));
    moveBaseTo(o, plane.anchor);
    return o;
}

class Spreader {
public:
    Spreader(SketchTree& tree, const SketchCamera& camera)
        : tree_(tree), cam_(camera), children_(childrenOf(tree)), index_(indexById(tree)), oldAxes_(tree.branches.size()),
          newAxes_(tree.branches.size()), slot_(tree.branches.size(), 90.0), sign_(tree.branches.size(), 1.0)
    {
        original_.reserve(tree.branches.size());
        for (const SketchBranch& b : tree.branches)
            original_.push_back(b.shape);
    }

    void run()
    {
        for (size_t i = 0; i < tree_.branches.size(); ++i) {
            SketchBranch& b = tree_.branches[i];
            int p = b.parent < index_.size() ? index_[b.parent] : -1;
            if (p >= 0)
                place(b, size_t(p), i);
            planSlots(i);
        }
    }

private:
    // Axes are made only where needed: a subtree that does not move costs nothing.
    const Axis& oldAxis(size_t i)
    {
        if (!oldAxes_[i])
            oldAxes_[i] = axisOf(original_[i]->outline);
        return *oldAxes_[i];
    }

    const Axis& newAxis(size_t i)
    {
        if (tree_.branches[i].shape == original_[i])
            return oldAxis(i);
        if (!newAxes_[i])
            newAxes_[i] = axisOf(tree_.branches[i].shape->outline);
        return *newAxes_[i];
    }

    // Slots for the drawn children of branch i, now that i has its new axis.
    void planSlots(size_t i)
    {
        std::vector<DrawnChild> sides[2];
        for (int c : children_[i]) {
            const SketchBranch& child = tree_.branches[size_t(c)];
            if (!child.shape->drawn)
                continue;
            SightFrame f = sightFrame(newAxis(i), child.position, cam_);
            Axis drawn = axisOf(*child.shape->drawn);
            double s = glm::dot(drawn.points.back() - drawn.points.front(), f.side) >= 0 ? 1.0 : -1.0;
            sign_[size_t(c)] = s;
            sides[s > 0 ? 0 : 1].push_back({c, s, drawn.length()});
        }
        for (auto& side : sides)
            assignSlots(side, slot_);
    }

    void place(SketchBranch& b, size_t p, size_t i)
    {
        if (b.shape->drawn) {
            SightFrame f = sightFrame(newAxis(p), b.position, cam_);
            double theta = slot_[i] * kPi / 180.0;
            SlotPlane plane{f.anchor, f.tangent, std::cos(theta) * f.sight + std::sin(theta) * sign_[i] * f.side,
                            sign_[i] * f.side};
            Outline spread = spreadOutline(*b.shape->drawn, plane, cam_, tree_.spreadRule);
            if (!(spread == b.shape->outline))
                b = withShape(b, BranchShape{std::move(spread), b.shape->drawn});
            return;
        }
        // Placed and predicted branches ride on their parent rigidly.
        if (tree_.branches[p].shape == original_[p])
            return;
        Similarity map{frameAt(oldAxis(p), b.position), frameAt(newAxis(p), b.position), 1.0};
        if (map.from.origin == map.to.origin && map.from.basis == map.to.basis)
            return;
        b = withShape(b, BranchShape{transformed(b.shape->outline, map), b.shape->drawn});
    }

    SketchTree& tree_;
    CameraModel cam_;
    std::vector<std::vector<int>> children_;
    std::vector<int> index_;
    std::vector<std::shared_ptr<const BranchShape>> original_;
    std::vector<std::optional<Axis>> oldAxes_, newAxes_;
    std::vector<double> slot_, sign_;
};

} // namespace

EditResult spreadTree(SketchTree& tree, const std::optional<SketchCamera>& camera)
{
    if (tree.branches.empty() || !tree.view)
        return {false, "tree", "the tree has no trunk to spread around"};
    Spreader(tree, camera.value_or(*tree.view)).run();
    tree.spread = true;
    return {};
}

double sightAzimuth(const Axis& parent, double t, const Axis& child, const CameraModel& camera)
{
    SightFrame f = sightFrame(parent, t, camera);
    glm::dvec3 d = baseDirection(child);
    glm::dvec3 perp = d - glm::dot(d, f.tangent) * f.tangent;
    double l = glm::length(perp);
    if (l < 1e-12)
        return 0;
    return std::acos(std::clamp(glm::dot(perp / l, f.sight), -1.0, 1.0)) * 180.0 / kPi;
}

} // namespace sketch
