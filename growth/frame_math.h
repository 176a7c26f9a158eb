// Frames along branches, shared by the grower, the bark mesher and leaf placement (internal to
// growth/). One definition, so the grown frames and the meshed rings agree bit for bit.
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>

namespace growth::detail {

// A unit vector perpendicular to d, chosen deterministically.
inline glm::vec3 perpendicular(glm::vec3 d)
{
    glm::vec3 ref = std::fabs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    return glm::normalize(glm::cross(d, ref));
}

// Projection transport: the frame normal carried onto a new tangent (rotation-minimizing for the
// small turns between internodes).
inline glm::vec3 transport(glm::vec3 n, glm::vec3 tangent)
{
    glm::vec3 p = n - glm::dot(n, tangent) * tangent;
    float len = glm::length(p);
    return len > 1e-5f ? p / len : perpendicular(tangent);
}

} // namespace growth::detail
