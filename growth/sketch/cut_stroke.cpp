#include "cut_stroke.h"

#include "branch_axis.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace sketch {
namespace {

double cross2(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

// Where segments pq and ab properly cross: the fraction along ab, or a negative number. A crossing
// at ab's very start counts, at its end not, so a stroke through a joint of the axis counts once.
double crossing(glm::dvec2 p, glm::dvec2 q, glm::dvec2 a, glm::dvec2 b)
{
    glm::dvec2 r = q - p, s = b - a;
    double d = cross2(r, s);
    if (std::fabs(d) < 1e-12)
        return -1;
    double t = cross2(a - p, s) / d, u = cross2(a - p, r) / d;
    return t >= 0 && t < 1 && u >= 0 && u < 1 ? u : -1;
}

} // namespace

void StrokeHitTest::begin(const SketchTree& tree, const SketchCamera& camera)
{
    tree_ = &tree;
    camera_.emplace(camera);
    const size_t n = tree.branches.size();
    branches_.resize(n);
    depth_.assign(n, 0);
    stroke_.clear();
    const std::vector<int> index = indexById(tree);
    const double focal = camera_->focalPixels();
    for (size_t i = 0; i < n; ++i) {
        const Outline& o = tree.branches[i].shape->outline;
        Projected& p = branches_[i];
        p.crossings = 0;
        p.projected = false;
        // The screen box of the sphere around the axis's box, when the sphere is in front of the eye.
        glm::dvec3 lo3(1e300), hi3(-1e300);
        for (size_t k = 0; k < o.left.size(); ++k) {
            glm::dvec3 m = 0.5 * (o.left[k] + o.right[k]);
            lo3 = glm::min(lo3, m);
            hi3 = glm::max(hi3, m);
        }
        const glm::dvec3 centre = 0.5 * (lo3 + hi3);
        const double radius = 0.5 * glm::length(hi3 - lo3);
        const double depth = glm::dot(centre - camera_->eye(), camera_->forward());
        if (depth - radius > 1e-3) {
            // A point d from the centre moves on screen by at most r (f + |c - principal|) / (z - r)
            // along each axis (the second term for a centre off the view axis); plus a pixel of margin.
            glm::dvec2 c = camera_->project(centre);
            glm::dvec2 off = glm::abs(c - camera_->principalPoint());
            glm::dvec2 r = radius * (glm::dvec2(focal) + off) / (depth - radius) + glm::dvec2(1.0);
            p.lo = c - r;
            p.hi = c + r;
        } else {
            project(i);
        }
        uint32_t parent = tree.branches[i].parent;
        int pi = parent < index.size() ? index[parent] : -1;
        depth_[i] = pi >= 0 ? depth_[size_t(pi)] + 1 : 0;
    }
}

void StrokeHitTest::project(size_t i)
{
    const Outline& o = tree_->branches[i].shape->outline;
    Projected& p = branches_[i];
    p.axis.resize(o.left.size());
    for (size_t k = 0; k < o.left.size(); ++k)
        p.axis[k] = camera_->project(0.5 * (o.left[k] + o.right[k]));
    p.lo = p.hi = p.axis.empty() ? glm::dvec2(0) : p.axis[0];
    for (glm::dvec2 q : p.axis) {
        p.lo = glm::min(p.lo, q);
        p.hi = glm::max(p.hi, q);
    }
    p.projected = true;
}

void StrokeHitTest::add(glm::dvec2 point)
{
    if (!std::isfinite(point.x) || !std::isfinite(point.y))
        return;
    stroke_.push_back(point);
    if (stroke_.size() < 2)
        return;
    glm::dvec2 p = stroke_[stroke_.size() - 2], q = point;
    glm::dvec2 lo = glm::min(p, q), hi = glm::max(p, q);
    auto misses = [&](const Projected& b) { return hi.x < b.lo.x || lo.x > b.hi.x || hi.y < b.lo.y || lo.y > b.hi.y; };
    for (size_t i = 0; i < branches_.size(); ++i) {
        Projected& b = branches_[i];
        if (misses(b))
            continue;
        if (!b.projected) {
            project(i);
            if (misses(b))
                continue;
        }
        for (size_t s = 0; s + 1 < b.axis.size(); ++s) {
            double u = crossing(p, q, b.axis[s], b.axis[s + 1]);
            if (u < 0)
                continue;
            if (b.crossings++ == 0) {
                b.firstSegment = s;
                b.firstU = u;
            }
        }
    }
}

StrokeTarget StrokeHitTest::target() const
{
    StrokeTarget best;
    int bestDepth = 0;
    for (size_t i = 0; i < branches_.size(); ++i) {
        const Projected& b = branches_[i];
        if (b.crossings == 0)
            continue;
        bool better = best.branch < 0 || b.crossings > best.crossings ||
                      (b.crossings == best.crossings && depth_[i] < bestDepth);
        if (!better)
            continue;
        best.branch = int(i);
        best.id = tree_->branches[i].id;
        best.crossings = b.crossings;
        best.cutAt = arcAtSample(axisOf(tree_->branches[i].shape->outline), b.firstSegment, b.firstU);
        bestDepth = depth_[i];
    }
    return best;
}

namespace {

// The branch truncated at normalized arc length c; children beyond it go, those below keep their
// place in the world (positions rescaled to the shorter axis).
void cutBranch(SketchTree& tree, int index, double c)
{
    SketchBranch& b = tree.branches[size_t(index)];
    Axis axis = axisOf(b.shape->outline);
    double sample = sampleAt(axis, c);
    BranchShape shape = *b.shape;
    shape.outline = truncated(shape.outline, sample);
    if (shape.drawn)
        shape.drawn = truncated(*shape.drawn, sample);
    b = withShape(b, std::move(shape));
    const uint32_t id = b.id;
    std::vector<char> gone(tree.branches.size(), 0);
    for (size_t i = 0; i < tree.branches.size(); ++i) {
        SketchBranch& child = tree.branches[i];
        if (child.parent != id)
            continue;
        if (child.position > c)
            gone[i] = 1;
        else
            child.position = std::min(1.0, child.position / c);
    }
    removeSubtrees(tree, std::move(gone));
}

} // namespace

EditResult applyStroke(SketchTree& tree, const SketchCamera& camera, const Stroke& points)
{
    if (points.size() < 2)
        return {false, "points", "a stroke needs at least 2 points"};
    StrokeHitTest hits;
    hits.begin(tree, camera);
    for (glm::dvec2 p : points)
        hits.add(p);
    StrokeTarget t = hits.target();
    if (t.branch < 0)
        return {false, "points", "the stroke crosses no branch"};
    const double length = axisOf(tree.branches[size_t(t.branch)].shape->outline).length();
    if (t.erase() || t.cutAt * length < 1e-3) {
        std::vector<char> gone(tree.branches.size(), 0);
        gone[size_t(t.branch)] = 1;
        removeSubtrees(tree, std::move(gone));
        if (tree.branches.empty())
            tree.spread = false;
    } else {
        cutBranch(tree, t.branch, t.cutAt);
    }
    return {};
}

} // namespace sketch
