// fitEnvelope(): the tree's global shape from a closed stroke drawn around it (one of the thesis users'
// wishes, Ch. 5; docs/sketch-model.md, "Envelope").
#include "branch_axis.h"
#include "sketch_camera.h"
#include "sketch_edit.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <optional>

namespace sketch {
namespace {

constexpr double kMinScale = 0.05, kMaxScale = 20;

double cross2(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

// The smallest s > 0 where from + s * dir meets the closed polygon, if any.
std::optional<double> rayHit(const Stroke& polygon, glm::dvec2 from, glm::dvec2 dir)
{
    std::optional<double> best;
    for (size_t i = 0; i < polygon.size(); ++i) {
        glm::dvec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()], e = b - a;
        double d = cross2(dir, e);
        if (std::fabs(d) < 1e-12)
            continue;
        double s = cross2(a - from, e) / d, u = cross2(a - from, dir) / d;
        if (s > 1e-9 && u >= 0 && u <= 1 && (!best || s < *best))
            best = s;
    }
    return best;
}

// The outline with its axis stretched by `scale` about its base and moved to start at `base`; the
// radii (half-widths) stay: an envelope changes lengths, not thickness.
Outline stretched(const Outline& o, glm::dvec3 base, double scale)
{
    const glm::dvec3 from = 0.5 * (o.left[0] + o.right[0]);
    Outline out;
    for (size_t i = 0; i < o.left.size(); ++i) {
        glm::dvec3 mid = 0.5 * (o.left[i] + o.right[i]);
        glm::dvec3 to = base + scale * (mid - from);
        out.left.push_back(to + (o.left[i] - mid));
        out.right.push_back(to + (o.right[i] - mid));
    }
    return out;
}

// Stretches branch `index` (its base staying at `base`) and every branch below it by `scale`, each
// child moved onto its parent's stretched axis at its position (the drawn outlines likewise).
void stretchSubtree(SketchTree& tree, const std::vector<std::vector<int>>& children, int index, glm::dvec3 base,
                    std::optional<glm::dvec3> drawnBase, double scale)
{
    SketchBranch& b = tree.branches[size_t(index)];
    BranchShape shape{stretched(b.shape->outline, base, scale), std::nullopt};
    if (b.shape->drawn)
        shape.drawn = stretched(*b.shape->drawn, drawnBase.value_or(base), scale);
    b = withShape(b, std::move(shape));
    const Axis axis = axisOf(b.shape->outline);
    const std::optional<Axis> drawn = b.shape->drawn ? std::optional<Axis>(axisOf(*b.shape->drawn)) : std::nullopt;
    for (int c : children[size_t(index)]) {
        const double t = tree.branches[size_t(c)].position;
        stretchSubtree(tree, children, c, pointAt(axis, t), drawn ? std::optional(pointAt(*drawn, t)) : std::nullopt, scale);
    }
}

} // namespace

EditResult fitEnvelope(SketchTree& tree, const SketchCamera& camera, const Stroke& polygon)
{
    if (polygon.size() < 3)
        return {false, "points", "an envelope needs at least 3 points"};
    if (tree.branches.empty())
        return {false, "points", "the tree has no branches to fit"};
    CameraModel cam(camera);
    const std::vector<std::vector<int>> children = childrenOf(tree);
    int fitted = 0;
    for (int c : children[0]) {
        const SketchBranch& b = tree.branches[size_t(c)];
        if (b.kind == BranchKind::Predicted)
            continue;
        Axis axis = axisOf(b.shape->outline);
        glm::dvec2 base = cam.project(axis.points.front()), tip = cam.project(axis.points.back());
        std::optional<double> s = rayHit(polygon, base, tip - base);
        if (!s || *s < kMinScale || *s > kMaxScale)
            continue;
        // Perspective: stretching in 3D does not stretch the picture exactly as much; a few secant
        // steps put the tip on the envelope (within a small fraction of a pixel).
        const glm::dvec2 hit = base + *s * (tip - base);
        for (int k = 0; k < 6; ++k) {
            glm::dvec3 tip3 = axis.points.front() + *s * (axis.points.back() - axis.points.front());
            double reached = glm::length(cam.project(tip3) - base);
            if (reached < 1e-9)
                break;
            *s *= glm::length(hit - base) / reached;
        }
        if (*s < kMinScale || *s > kMaxScale)
            continue;
        std::optional<glm::dvec3> drawnBase;
        if (b.shape->drawn)
            drawnBase = axisOf(*b.shape->drawn).points.front();
        stretchSubtree(tree, children, c, axis.points.front(), drawnBase, *s);
        ++fitted;
    }
    if (fitted == 0)
        return {false, "points", "no branch of the trunk reaches toward the envelope"};
    return {};
}

} // namespace sketch
