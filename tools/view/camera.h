// The window's fly-through camera: yaw and pitch from mouse motion, flying in the view's frame at a
// speed the wheel changes, and framing a selection.
#pragma once

#include "view/picking.h"

#include "engine/render_types.h"

#include <glm/vec3.hpp>

namespace sylva {

class FlyCamera {
public:
    explicit FlyCamera(const engine::Camera& start);

    // move: x right, y up, z forward, each in [-1, 1]; dt seconds.
    void fly(glm::vec3 move, float dt);
    // Mouse motion in pixels: yaw right, pitch down.
    void look(float dx, float dy);
    // Wheel clicks: each multiplies the speed by 1.25.
    void changeSpeed(float clicks);
    // Moves back along the view direction until `bounds` fills the view.
    void frame(const Bounds& bounds);

    const engine::Camera& camera() const { return camera_; }
    float yaw() const { return yaw_; }
    float pitch() const { return pitch_; }
    float speed() const { return speed_; }

private:
    void updateForward();

    engine::Camera camera_;
    float yaw_ = 0, pitch_ = 0; // radians; yaw 0 looks along +z
    float speed_ = 6.0f;        // metres per second
};

} // namespace sylva
