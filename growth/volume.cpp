#include "volume.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace growth {

namespace {
constexpr glm::vec3 kUp = {0, 1, 0};
}

void refreshDerived(Volume& v)
{
    glm::vec3 d = v.ct - v.cb;
    v.height = glm::length(d);
    assert(v.height > 0.0f);
    v.axis = d / v.height;

    // Kim 2013, Eq. 1: e_s, the external force from the volume's inclination (docs/growth_model.md).
    v.slopeForce = v.params.slopeForce * (v.axis - kUp);
    if (v.lineTilt != 0.0f) {
        glm::vec3 side = glm::cross(v.axis, v.planeNormal);
        float len = glm::length(side);
        if (len > 1e-6f)
            v.slopeForce += v.params.tiltForce * v.lineTilt * (side / len);
    }
}

Volume makeVolume(glm::vec3 cb, glm::vec3 ct, float wb, float wt, const VolumeParams& params)
{
    assert(wb >= 0.0f && wt >= 0.0f);
    Volume v;
    v.cb = cb;
    v.ct = ct;
    v.wb = wb;
    v.wt = wt;
    v.attach = cb;
    v.params = params;
    refreshDerived(v);
    return v;
}

AxialCoords axialCoords(const Volume& v, glm::vec3 p)
{
    glm::vec3 d = p - v.cb;
    float along = glm::dot(d, v.axis);
    glm::vec3 off = d - along * v.axis;
    return {along / v.height, glm::length(off)};
}

bool contains(const Volume& v, glm::vec3 p, float tolerance)
{
    AxialCoords c = axialCoords(v, p);
    float along = c.s * v.height;
    if (along < -tolerance || along > v.height + tolerance)
        return false;
    return c.radial <= radiusAt(v, std::clamp(c.s, 0.0f, 1.0f)) + tolerance;
}

float signedDistance(const Volume& v, glm::vec3 p)
{
    AxialCoords c = axialCoords(v, p);
    float along = c.s * v.height;
    float capDistance = std::max(-along, along - v.height);
    float sideDistance = c.radial - radiusAt(v, std::clamp(c.s, 0.0f, 1.0f));
    return std::max(capDistance, sideDistance);
}

void translate(Volume& v, glm::vec3 delta)
{
    v.cb += delta;
    v.ct += delta;
    v.attach += delta;
}

} // namespace growth
