// A sketched branch's medial axis from its outlines, and the geometry every sketch operation shares:
// points, tangents and frames at a normalized position, arc-length resampling of strokes, and the
// similarity maps that carry a branch (and its subtree) from one parent frame to another.
#pragma once

#include "sketch_tree.h"

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>

#include <vector>

namespace sketch {

struct Axis {
    std::vector<glm::dvec3> points; // midpoints of paired outline samples
    std::vector<double> radius;     // half the distance between them
    std::vector<double> arc;        // arc length from the base, metres
    double length() const { return arc.empty() ? 0.0 : arc.back(); }
};

Axis axisOf(const Outline& outline);

// At normalized arc length t in [0, 1] (clamped).
glm::dvec3 pointAt(const Axis& axis, double t);
double radiusAt(const Axis& axis, double t);
glm::dvec3 tangentAt(const Axis& axis, double t);

// The branch's base direction: from its base to its axis point at 20% of its length (a hand-drawn
// first segment is too noisy to stand for the whole branch).
glm::dvec3 baseDirection(const Axis& axis);

// An orthonormal frame on the axis: tangent, and a normal carried by parallel transport from the base,
// where it is the world up (+Y) made perpendicular to the tangent (+X for a vertical-ish base).
struct Frame {
    glm::dvec3 origin{0};
    glm::dmat3 basis{1}; // columns: tangent, normal, binormal
};
Frame frameAt(const Axis& axis, double t);

// p -> to.origin + scale * to.basis * from.basis^T * (p - from.origin).
struct Similarity {
    Frame from, to;
    double scale = 1;
    glm::dvec3 apply(glm::dvec3 p) const;
};
Outline transformed(const Outline& outline, const Similarity& map);

// Moves the outline so its base midpoint is `base`.
void moveBaseTo(Outline& outline, glm::dvec3 base);

// A polyline resampled into n >= 2 points evenly spaced by arc length (both ends kept).
std::vector<glm::dvec2> resample(const std::vector<glm::dvec2>& stroke, int n);
std::vector<glm::dvec3> resample(const std::vector<glm::dvec3>& line, int n);

// Polyline length.
double lengthOf(const std::vector<glm::dvec2>& stroke);

// The nearest point of a 2D polyline to `p`: its normalized arc length and its distance.
struct Nearest {
    double t = 0;           // normalized 2D arc length
    double distance = 1e300;
    size_t segment = 0;     // the segment it lies on and the fraction along it
    double u = 0;
};
Nearest nearestOnPolyline(const std::vector<glm::dvec2>& line, glm::dvec2 p);

// Samples [0, k] of an outline plus the point at fractional sample index `cut` (k = floor(cut)): the
// branch truncated there. Requires 0 < cut <= count - 1.
Outline truncated(const Outline& outline, double cut);

// The fractional sample index where the axis reaches normalized arc length t, and back.
double sampleAt(const Axis& axis, double t);
double arcAtSample(const Axis& axis, size_t segment, double u);

} // namespace sketch
