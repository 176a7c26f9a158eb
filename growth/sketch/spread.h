// 3D spread (thesis Sec. 4.3; docs/sketch-model.md, "Spread"): the rule's constants and the angle it
// assigns, measured back from a spread tree (for `sylva inspect` and the tests).
#pragma once

#include "branch_axis.h"
#include "sketch_camera.h"

namespace sketch {

// The bounded rule (our default): a point of a spread branch may end at most this many times farther
// from its parent's axis line than it was drawn; the thesis rule has no bound (1 / sin of the slot).
constexpr double kSpreadStretchLimit = 1.25;

// The angle in degrees, [0, 180], between a child's base direction and the sight vector through its
// attach point, both taken perpendicular to the parent's tangent there: 0 points away from the viewer,
// 90 lies in the screen plane, 180 points at the viewer.
double sightAzimuth(const Axis& parent, double t, const Axis& child, const CameraModel& camera);

} // namespace sketch
