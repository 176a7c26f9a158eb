// The fly-through camera, tree picking and the window's ImGui panel for `sylva view`.
#pragma once

#include "grown/grown_scene.h"

#include "engine/render_types.h"
#include "engine/renderer.h"
#include "engine/vk/device.h"

#include <glm/vec3.hpp>

#include <optional>

namespace sylva {

struct Bounds {
    glm::vec3 min{0}, max{0};
};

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

// A world point in tree t's local frame (its base at the origin, unrotated, unscaled), and back.
glm::vec3 worldToTree(const scene::ExpandedTree& t, glm::vec3 p);
glm::vec3 treeToWorld(const scene::ExpandedTree& t, glm::vec3 p);

// The view ray through window pixel (x, y) of a w x h window: origin and unit direction.
void viewRay(const engine::Camera& camera, float x, float y, float w, float h, glm::vec3& origin, glm::vec3& dir);

// World-space bounds of tree i (index into grown.trees).
Bounds treeBounds(const GrownScene& grown, uint32_t tree);

// The tree under window pixel (x, y) (top-left origin) for a window of w x h pixels: the nearest
// tree whose bounds the view ray crosses and whose branches or leaves pass within reach of it.
std::optional<uint32_t> pickTree(const GrownScene& grown, const engine::Camera& camera, float x, float y, float w,
                                 float h);

struct TrunkHit {
    glm::vec3 point;   // tree-local point on the trunk's axis
    int volume;        // the volume the trunk grows through there (the stack volume it started in)
};

// The nearest trunk (the main one or an independent volume's sub-trunk) of tree `tree` under the
// pixel: where an independent-branch volume attaches (Kim 2013, Algorithm 2).
std::optional<TrunkHit> pickTrunk(const GrownScene& grown, size_t tree, const engine::Camera& camera, float x, float y,
                                  float w, float h);

// Uploads the instances again with `selected` highlighted.
void uploadInstances(const GrownScene& grown, engine::Renderer& renderer, std::optional<uint32_t> selected);

// The ImGui panel: scene statistics, frame time, and the selected tree's volumes with their parameters.
void drawPanel(const GrownScene& grown, const engine::Device& device, const engine::FrameStats& stats, double frameMs,
               const FlyCamera& camera, std::optional<uint32_t> selected);

} // namespace sylva
