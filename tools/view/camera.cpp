#include "view/camera.h"

#include "engine/look_at.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace sylva {

namespace {

constexpr float kPitchLimit = 1.55f;
constexpr float kLookRadiansPerPixel = 0.004f;

} // namespace

FlyCamera::FlyCamera(const engine::Camera& start) : camera_(start)
{
    glm::vec3 f = glm::normalize(start.forward);
    yaw_ = std::atan2(f.x, f.z);
    pitch_ = std::asin(std::clamp(f.y, -1.0f, 1.0f));
    updateForward();
}

void FlyCamera::updateForward()
{
    camera_.forward = glm::vec3(std::sin(yaw_) * std::cos(pitch_), std::sin(pitch_), std::cos(yaw_) * std::cos(pitch_));
    camera_.up = glm::vec3(0, 1, 0);
}

void FlyCamera::fly(glm::vec3 move, float dt)
{
    const glm::vec3 right = engine::viewAxes(camera_.forward, glm::vec3(0, 1, 0)).right;
    camera_.position += (camera_.forward * move.z + right * move.x + glm::vec3(0, 1, 0) * move.y) * speed_ * dt;
}

void FlyCamera::look(float dx, float dy)
{
    yaw_ -= dx * kLookRadiansPerPixel;
    pitch_ = std::clamp(pitch_ - dy * kLookRadiansPerPixel, -kPitchLimit, kPitchLimit);
    updateForward();
}

void FlyCamera::changeSpeed(float clicks) { speed_ = std::clamp(speed_ * std::pow(1.25f, clicks), 0.2f, 500.0f); }

void FlyCamera::frame(const Bounds& b)
{
    glm::vec3 centre = 0.5f * (b.min + b.max);
    float radius = 0.5f * glm::length(b.max - b.min);
    float distance = radius / std::tan(0.5f * camera_.fovY) * 1.1f;
    camera_.position = centre - camera_.forward * distance;
}

} // namespace sylva
