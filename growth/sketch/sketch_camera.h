// Pixels to rays and points to pixels for a SketchCamera (sketch_tree.h), and a world camera brought
// into a tree's local frame. Strokes arrive as pixel coordinates of an explicit camera, so a replay
// script reproduces exactly what a drawing in the window did.
#pragma once

#include "sketch_tree.h"

#include <glm/vec2.hpp>

#include <vector>

namespace sketch {

struct Ray {
    glm::dvec3 origin;
    glm::dvec3 direction; // unit
};

class CameraModel {
public:
    explicit CameraModel(const SketchCamera& camera);

    // The ray from the eye through pixel (x, y).
    Ray ray(glm::dvec2 pixel) const;

    // The pixel that `p` projects to; depth > 0 in front of the camera (metres along the view axis).
    glm::dvec2 project(glm::dvec3 p, double* depth = nullptr) const;

    glm::dvec3 forward() const { return forward_; }
    // Pixels per metre at one metre's depth (the same across and up).
    double focalPixels() const { return 0.5 * height_ / tanHalf_; }
    // The pixel the view axis goes through (the image's centre).
    glm::dvec2 principalPoint() const { return {0.5 * width_, 0.5 * height_}; }
    glm::dvec3 eye() const { return eye_; }

    // Where the ray through `pixel` meets the plane through `point` facing the camera (the screen-parallel
    // drawing plane through it).
    glm::dvec3 onScreenPlane(glm::dvec2 pixel, glm::dvec3 point) const;

private:
    glm::dvec3 eye_, forward_, right_, up_;
    double tanHalf_, aspect_, width_, height_;
};

// Every point projected.
std::vector<glm::dvec2> projected(const CameraModel& camera, const std::vector<glm::dvec3>& points);

// A camera given in world metres seen from the tree placed at `base` (world) and turned by
// `rotation` radians about +Y: the same camera in tree-local metres.
SketchCamera treeLocalCamera(const SketchCamera& world, glm::dvec3 base, double rotation);

// `v` turned by `angle` radians about +Y (the tree's rotation; the renderer's quaternion convention).
glm::dvec3 rotateY(glm::dvec3 v, double angle);

// Intersection of a ray with the plane through `point` with normal `normal`; false when parallel or
// behind the origin.
bool rayPlane(const Ray& ray, glm::dvec3 point, glm::dvec3 normal, glm::dvec3& hit);

} // namespace sketch
