// sketchBranch(): two outline strokes become a branch; sketchTwig(): one stroke becomes a thin one
// (docs/sketch-model.md, "Drawing a branch").
#include "branch_axis.h"
#include "sketch_camera.h"
#include "sketch_edit.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace sketch {
namespace {

constexpr double kPixelsPerSample = 10; // outline samples every 10 px of the longer stroke
constexpr int kMinDrawnSamples = 4;
constexpr int kMaxDrawnSamples = 64;
constexpr double kMinStrokePixels = 3;
constexpr double kTwigRadiusShare = 0.5; // a twig starts at half its parent's radius there

struct Pair {
    Stroke left, right;
};

// Both strokes resampled to one count and running the same way (the right one reversed when its
// start lies nearer the left one's end).
Pair pairStrokes(const Stroke& left, const Stroke& right)
{
    double longer = std::max(lengthOf(left), lengthOf(right));
    int n = std::clamp(int(std::lround(longer / kPixelsPerSample)) + 1, kMinDrawnSamples, kMaxDrawnSamples);
    Pair p{resample(left, n), resample(right, n)};
    double same = glm::length(p.left.front() - p.right.front()) + glm::length(p.left.back() - p.right.back());
    double crossed = glm::length(p.left.front() - p.right.back()) + glm::length(p.left.back() - p.right.front());
    if (crossed < same)
        std::reverse(p.right.begin(), p.right.end());
    return p;
}

void reversePair(Pair& p)
{
    std::reverse(p.left.begin(), p.left.end());
    std::reverse(p.right.begin(), p.right.end());
}

glm::dvec2 endMid(const Pair& p, bool last)
{
    return last ? 0.5 * (p.left.back() + p.right.back()) : 0.5 * (p.left.front() + p.right.front());
}

// The pair lifted onto the screen-parallel plane through `anchor`, then moved so its base midpoint is
// `anchor`.
Outline liftOnto(const Pair& p, const CameraModel& cam, glm::dvec3 anchor)
{
    Outline o;
    for (glm::dvec2 q : p.left)
        o.left.push_back(cam.onScreenPlane(q, anchor));
    for (glm::dvec2 q : p.right)
        o.right.push_back(cam.onScreenPlane(q, anchor));
    moveBaseTo(o, anchor);
    return o;
}

struct Attach {
    int branch = -1;
    double t = 0; // normalized 3D arc length on that branch
    bool tipFirst = false;
};

// The nearest existing (not predicted) branch to either end of the pair, on screen.
Attach nearestBranch(const SketchTree& tree, const CameraModel& cam, const Pair& pair)
{
    Attach best;
    double bestDistance = 1e300;
    for (size_t i = 0; i < tree.branches.size(); ++i) {
        const SketchBranch& b = tree.branches[i];
        if (b.kind == BranchKind::Predicted)
            continue;
        Axis axis = axisOf(b.shape->outline);
        std::vector<glm::dvec2> screen = projected(cam, axis.points);
        for (bool last : {false, true}) {
            Nearest n = nearestOnPolyline(screen, endMid(pair, last));
            if (n.distance < bestDistance) {
                bestDistance = n.distance;
                best = {int(i), arcAtSample(axis, n.segment, n.u), last};
            }
        }
    }
    return best;
}

bool finite(const Stroke& s)
{
    return std::all_of(s.begin(), s.end(), [](glm::dvec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); });
}

EditResult checkStrokes(const Stroke& left, const Stroke& right)
{
    for (const auto& [stroke, name] : {std::pair{&left, "left"}, std::pair{&right, "right"}}) {
        if (stroke->size() < 2)
            return {false, name, "a stroke needs at least 2 points"};
        if (!finite(*stroke))
            return {false, name, "a stroke point is not a finite number"};
    }
    if (std::max(lengthOf(left), lengthOf(right)) < kMinStrokePixels)
        return {false, "left", "the strokes are shorter than 3 pixels"};
    return {};
}

// Appends a child of branch `parent` at normalized position t with `outline` (flat: also its drawn
// outline when the tree is not spread yet).
void appendChild(SketchTree& tree, int parent, double t, Outline outline)
{
    SketchBranch b;
    b.id = tree.nextId++;
    b.parent = tree.branches[size_t(parent)].id;
    b.position = t;
    b.kind = BranchKind::Sketched;
    BranchShape shape{std::move(outline), std::nullopt};
    if (!tree.spread)
        shape.drawn = shape.outline;
    b.shape = std::make_shared<const BranchShape>(std::move(shape));
    tree.branches.push_back(std::move(b));
}

// A twig's outlines around its lifted axis: in the drawing plane, the radius tapering linearly from
// `base` to 15% of it at the tip.
Outline twigOutline(const std::vector<glm::dvec3>& axis, glm::dvec3 forward, double base)
{
    Outline o;
    double total = 0;
    std::vector<double> arc(axis.size(), 0.0);
    for (size_t i = 1; i < axis.size(); ++i)
        arc[i] = total += glm::length(axis[i] - axis[i - 1]);
    for (size_t i = 0; i < axis.size(); ++i) {
        glm::dvec3 tangent = axis[std::min(i + 1, axis.size() - 1)] - axis[i > 0 ? i - 1 : 0];
        glm::dvec3 side = glm::cross(forward, tangent);
        double l = glm::length(side);
        side = l > 1e-12 ? side / l : glm::dvec3(1, 0, 0);
        double r = base * (1.0 - 0.85 * (total > 0 ? arc[i] / total : 0.0));
        o.left.push_back(axis[i] + r * side);
        o.right.push_back(axis[i] - r * side);
    }
    return o;
}

} // namespace

EditResult sketchBranch(SketchTree& tree, const SketchCamera& camera, const Stroke& left, const Stroke& right)
{
    if (EditResult e = checkStrokes(left, right); !e.ok)
        return e;
    CameraModel cam(camera);
    Pair pair = pairStrokes(left, right);
    if (tree.branches.empty()) {
        // The trunk grows from the lower end on screen, at the tree's base.
        if (endMid(pair, false).y < endMid(pair, true).y)
            reversePair(pair);
        SketchBranch b;
        b.id = tree.nextId++;
        b.shape = std::make_shared<const BranchShape>(BranchShape{liftOnto(pair, cam, glm::dvec3(0)), std::nullopt});
        tree.branches.push_back(std::move(b));
        tree.view = camera;
        tree.spread = false;
        return {};
    }
    Attach at = nearestBranch(tree, cam, pair);
    if (at.branch < 0)
        return {false, "left", "there is no branch to grow from (predicted branches must be picked first)"};
    if (at.tipFirst)
        reversePair(pair);
    glm::dvec3 anchor = pointAt(axisOf(tree.branches[size_t(at.branch)].shape->outline), at.t);
    appendChild(tree, at.branch, at.t, liftOnto(pair, cam, anchor));
    return {};
}

EditResult sketchTwig(SketchTree& tree, const SketchCamera& camera, const Stroke& points)
{
    if (EditResult e = checkStrokes(points, points); !e.ok)
        return {false, "points", e.error};
    if (tree.branches.empty())
        return {false, "points", "draw the trunk first (two outline strokes): a twig grows from a branch"};
    CameraModel cam(camera);
    Pair pair = pairStrokes(points, points);
    Attach at = nearestBranch(tree, cam, pair);
    if (at.branch < 0)
        return {false, "points", "there is no branch to grow from (predicted branches must be picked first)"};
    if (at.tipFirst)
        reversePair(pair);
    const Axis parent = axisOf(tree.branches[size_t(at.branch)].shape->outline);
    const glm::dvec3 anchor = pointAt(parent, at.t);
    std::vector<glm::dvec3> axis;
    for (glm::dvec2 q : pair.left)
        axis.push_back(cam.onScreenPlane(q, anchor));
    const glm::dvec3 shift = anchor - axis[0];
    for (glm::dvec3& q : axis)
        q += shift;
    appendChild(tree, at.branch, at.t, twigOutline(axis, cam.forward(), kTwigRadiusShare * radiusAt(parent, at.t)));
    return {};
}

} // namespace sketch
