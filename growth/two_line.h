// Two-line volume construction and stacked alignment (Kim 2013, Sec. 3.2, Fig. 2; docs/growth_model.md).
//
// A user draws a volume as two line segments, its bottom and top diameters, on a vertical plane through
// the tree's base that faces the camera. These pure functions turn the drawn lines into the internal
// volume (Fig. 3's pink area) and the slope force e_s, and align a stacked volume on the one below,
// giving the offset force e_g. The window and the scene loader both call them; nothing else holds
// this math.
#pragma once

#include "volume.h"

namespace growth {

struct DrawnLines {
    glm::vec3 bottom[2]; // end points of the bottom diameter (tree-local metres)
    glm::vec3 top[2];    // end points of the top diameter
    // Horizontal unit normal of the drawing plane, pointing from the plane toward the viewer (the
    // negated camera forward vector projected on the ground). side = cross(axis, planeNormal) is then
    // the viewer's right. (ours: the paper leaves the sign open.)
    glm::vec3 planeNormal;
};

struct TwoLineResult {
    Volume volume;     // internal volume: cb, ct at the midpoints, widths |line| * cos(theta)
    float thetaBottom; // tilt of the bottom line from the perpendicular to the axis, radians,
    float thetaTop;    // positive when the line's right end (along side) is higher along the axis
    glm::vec3 side;    // unit right vector in the plane, perpendicular to the axis
};

// Requires distinct midpoints. e_s = k_s * (a - up) + k_theta * 0.5 * (sin theta_t + sin theta_b) * side.
TwoLineResult volumeFromLines(const DrawnLines& lines, const VolumeParams& params = {});

struct StackAlignment {
    glm::vec3 movedBottom; // where the stacked volume's bottom centre goes: the lower volume's top centre
    glm::vec3 movement;    // m = drawn bottom centre - moved bottom centre
};

// Fig. 2b: the bottom centre of a volume stacked on `below` is moved onto the ray from below.cb
// through below.ct, at below.ct, so the two surfaces meet.
StackAlignment alignOnStack(const Volume& below, glm::vec3 drawnBottom);

// Aligns `v` (stacked on `below`) in place: moves cb, keeps the drawn ct, recomputes axis and height,
// and sets the offset force e_g = k_g * m / h + k_i * (a - a_below). The slope force is kept.
// Returns the alignment. Requires the moved bottom to differ from ct.
StackAlignment stackOn(Volume& v, const Volume& below);

} // namespace growth
