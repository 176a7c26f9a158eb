// Kim 2013, Sec. 3.2 and Fig. 2: growth volumes from two drawn lines, and stacked alignment.
#include "two_line.h"

#include <glm/geometric.hpp>

#include <cassert>
#include <cmath>

namespace growth {

namespace {

struct LineTilt {
    float theta; // tilt from the perpendicular to the axis, positive when the right end is higher
    float width; // |line| * cos(theta): the internal diameter
};

LineTilt measureLine(glm::vec3 p0, glm::vec3 p1, glm::vec3 axis, glm::vec3 side)
{
    glm::vec3 d = p1 - p0;
    float across = glm::dot(d, side);
    float along = glm::dot(d, axis);
    // Measure from the left end to the right end, whichever order the user drew them in.
    if (across < 0.0f) {
        across = -across;
        along = -along;
    }
    float theta = std::atan2(along, across);
    return {theta, glm::length(d) * std::cos(theta)};
}

} // namespace

TwoLineResult volumeFromLines(const DrawnLines& lines, const VolumeParams& params)
{
    glm::vec3 cb = 0.5f * (lines.bottom[0] + lines.bottom[1]);
    glm::vec3 ct = 0.5f * (lines.top[0] + lines.top[1]);
    glm::vec3 axis = glm::normalize(ct - cb);
    glm::vec3 side = glm::cross(axis, lines.planeNormal);
    float sideLength = glm::length(side);
    assert(sideLength > 1e-6f && "the axis must not be parallel to the plane normal");
    side /= sideLength;

    LineTilt bottom = measureLine(lines.bottom[0], lines.bottom[1], axis, side);
    LineTilt top = measureLine(lines.top[0], lines.top[1], axis, side);

    TwoLineResult r;
    r.volume = makeVolume(cb, ct, bottom.width, top.width, params);
    r.volume.planeNormal = lines.planeNormal;
    r.volume.lineTilt = 0.5f * (std::sin(top.theta) + std::sin(bottom.theta));
    refreshDerived(r.volume);
    r.thetaBottom = bottom.theta;
    r.thetaTop = top.theta;
    r.side = side;
    return r;
}

StackAlignment alignOnStack(const Volume& below, glm::vec3 drawnBottom)
{
    // The ray from below.cb through below.ct meets the top surface at below.ct.
    StackAlignment a;
    a.movedBottom = below.ct;
    a.movement = drawnBottom - a.movedBottom;
    return a;
}

StackAlignment stackOn(Volume& v, const Volume& below)
{
    StackAlignment a = alignOnStack(below, v.cb);
    v.cb = a.movedBottom;
    refreshDerived(v);
    // Kim 2013, Eq. 1: e_g from the user's offset and the change of inclination (docs/growth_model.md).
    v.offsetForce = v.params.offsetForce * a.movement / v.height +
                    v.params.inclinationForce * (v.axis - below.axis);
    return a;
}

} // namespace growth
