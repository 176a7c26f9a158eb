// A leaf shape drawn once (docs/sketch-model.md, "Leaf shape"): a closed stroke in any camera's pixels,
// only its 2D shape mattering, turned into the blade profile every leaf of a sketched tree takes.
#pragma once

#include <glm/vec2.hpp>

#include <optional>
#include <span>
#include <vector>

namespace sketch {

// The blade profile (SketchLeaves::blade) of a closed polygon (the last point joins the first). The
// midrib is the polygon's principal axis (of its vertices, area-weighted by the edges they start, so
// dense sampling along one side does not tilt it); the stalk is the axis's end nearer the first point.
// At each station the half-width is half the polygon's extent across the midrib there (from the
// farthest crossing on one side to the farthest on the other: an asymmetric drawing becomes a
// symmetric blade of the same width), divided by the polygon's length along the midrib and scaled to
// the blade's length on the card (0.85 of it), then clamped to kBladeMaxHalfWidth. nullopt for fewer
// than 3 points or a polygon without length or width.
std::optional<std::vector<double>> bladeProfile(std::span<const glm::dvec2> polygon);

} // namespace sketch
