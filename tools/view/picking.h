// Where the pointer points in the scene: the pick ray through a window pixel, tree bounds, and the
// tree, trunk or volume under the ray. Also the one place that maps between world space and a
// tree's local frame (its base at the origin, unrotated, unscaled).
#pragma once

#include "grown/grown_scene.h"

#include "engine/render_types.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>

namespace sylva {

struct Bounds {
    glm::vec3 min{0}, max{0};
};

// A world-space ray through a window pixel, and how wide a pixel is at unit distance along it.
struct PickRay {
    glm::vec3 origin{0};
    glm::vec3 dir{0, 0, 1}; // unit
    float radiansPerPixel = 0;
};

// The view ray through `pixel` (top-left origin) of a window of `size` pixels.
PickRay viewRay(const engine::Camera& camera, glm::vec2 pixel, glm::vec2 size);

// Window pixel of a world point; nothing when it is behind the camera.
std::optional<glm::vec2> projectToWindow(const engine::Camera& camera, glm::vec2 size, glm::vec3 world);

// The document's double-precision points and the window's float ones.
inline glm::vec3 toGlm(const scene::Vec3& v) { return glm::vec3(float(v[0]), float(v[1]), float(v[2])); }
inline scene::Vec3 toVec3(glm::vec3 p) { return {double(p.x), double(p.y), double(p.z)}; }

glm::vec3 worldToTree(const scene::ExpandedTree& t, glm::vec3 p);
glm::vec3 treeToWorld(const scene::ExpandedTree& t, glm::vec3 p);
// A direction (not a point) from world space into tree t's frame, unit length.
glm::vec3 worldDirectionToTree(const scene::ExpandedTree& t, glm::vec3 d);

// World-space bounds of tree i (index into grown.trees).
Bounds treeBounds(const GrownScene& grown, uint32_t tree);

// The nearest tree whose bounds the ray crosses and whose branches or leaves pass within reach of it.
std::optional<uint32_t> pickTree(const GrownScene& grown, const PickRay& ray);

struct TrunkHit {
    glm::vec3 point; // tree-local point on the trunk's axis
    int volume;      // the volume the trunk grows through there (the stack volume it started in)
};

// The nearest trunk (the main one or an independent volume's sub-trunk) of tree `tree` under the ray,
// within its bark plus 14 pixels: where an independent-branch volume attaches (Kim 2013, Algorithm 2).
std::optional<TrunkHit> pickTrunk(const GrownScene& grown, size_t tree, const PickRay& ray);

// The volume of tree `tree` whose wire frustum the ray passes nearest, relative to its radius there,
// within its wall; nothing when the ray misses every volume.
std::optional<int> pickVolume(const GrownScene& grown, size_t tree, const PickRay& ray);

} // namespace sylva
