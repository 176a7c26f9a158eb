// Frames along branches, shared by the grower, the bark mesher and leaf placement (internal to
// growth/). One definition, so the grown frames and the meshed rings agree bit for bit.
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cstdint>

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

// Linear RGB in [0, 1] as RGBA8 (R in the low byte, alpha 255).
inline uint32_t packColor(glm::vec3 c)
{
    auto byte = [](float x) { return uint32_t(std::clamp(x, 0.0f, 1.0f) * 255.0f + 0.5f); };
    return byte(c.x) | (byte(c.y) << 8) | (byte(c.z) << 16) | (255u << 24);
}

// The unit quaternion (x, y, z, w) of the rotation whose matrix has columns x, y, z (orthonormal,
// right-handed). Shepperd's method: take the largest of the four squared components for stability.
inline glm::vec4 quatFromBasis(glm::vec3 x, glm::vec3 y, glm::vec3 z)
{
    float trace = x.x + y.y + z.z;
    glm::vec4 q;
    if (trace > 0) {
        float s = 0.5f / std::sqrt(trace + 1.0f);
        q = {(y.z - z.y) * s, (z.x - x.z) * s, (x.y - y.x) * s, 0.25f / s};
    } else if (x.x > y.y && x.x > z.z) {
        float s = 2.0f * std::sqrt(1.0f + x.x - y.y - z.z);
        q = {0.25f * s, (y.x + x.y) / s, (z.x + x.z) / s, (y.z - z.y) / s};
    } else if (y.y > z.z) {
        float s = 2.0f * std::sqrt(1.0f + y.y - x.x - z.z);
        q = {(y.x + x.y) / s, 0.25f * s, (z.y + y.z) / s, (z.x - x.z) / s};
    } else {
        float s = 2.0f * std::sqrt(1.0f + z.z - x.x - y.y);
        q = {(z.x + x.z) / s, (z.y + y.z) / s, 0.25f * s, (x.y - y.x) / s};
    }
    return q / glm::length(q);
}

} // namespace growth::detail
