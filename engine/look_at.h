// The one way engine/ and tools/ build a view from a direction and an up vector. glm::lookAt alone
// takes cross(forward, up), which vanishes when the view is (anti)parallel to `up`: a camera looking
// straight down then gets a NaN matrix and draws nothing but sky. Here such a view gets another up
// vector; every other view is exactly what glm::lookAt gives (bit for bit, so images do not move).
#pragma once

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace engine {

// Below this |cross(forward, up)| of the two unit vectors (about 0.006 degrees) the view counts as vertical.
inline constexpr float kVerticalViewSine = 1e-4f;

// `up`, or, for a view (anti)parallel to it, a horizontal axis chosen so that pitching past the
// vertical turns the image smoothly: looking down along -y, the image's top shows +z (where a camera
// looking along +z and tipped down was facing); looking up along +y, it shows -z.
inline glm::vec3 viewUp(glm::vec3 forward, glm::vec3 up)
{
    const glm::vec3 f = glm::normalize(forward), u = glm::normalize(up);
    if (glm::length(glm::cross(f, u)) >= kVerticalViewSine)
        return up;
    const glm::vec3 axis = std::fabs(u.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
    return glm::dot(f, u) < 0 ? axis : -axis;
}

// glm::lookAt(eye, eye + forward, up) with viewUp's up vector.
inline glm::mat4 lookAlong(glm::vec3 eye, glm::vec3 forward, glm::vec3 up)
{
    return glm::lookAt(eye, eye + forward, viewUp(forward, up));
}

// The image's right and up directions in the world (unit), as lookAlong's view has them.
struct ViewAxes {
    glm::vec3 right, up;
};

inline ViewAxes viewAxes(glm::vec3 forward, glm::vec3 up)
{
    const glm::vec3 right = glm::normalize(glm::cross(forward, viewUp(forward, up)));
    return {right, glm::cross(right, forward)};
}

} // namespace engine
