#include "sketch_camera.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace sketch {

CameraModel::CameraModel(const SketchCamera& c)
    : eye_(c.position), forward_(glm::normalize(c.target - c.position)),
      tanHalf_(std::tan(0.5 * c.fovY * 3.14159265358979323846 / 180.0)), aspect_(double(c.width) / double(c.height)),
      width_(c.width), height_(c.height)
{
    right_ = glm::normalize(glm::cross(forward_, glm::dvec3(0, 1, 0)));
    up_ = glm::cross(right_, forward_);
}

Ray CameraModel::ray(glm::dvec2 pixel) const
{
    double x = (2.0 * pixel.x / width_ - 1.0) * tanHalf_ * aspect_;
    double y = (1.0 - 2.0 * pixel.y / height_) * tanHalf_;
    return {eye_, glm::normalize(forward_ + x * right_ + y * up_)};
}

glm::dvec2 CameraModel::project(glm::dvec3 p, double* depth) const
{
    glm::dvec3 d = p - eye_;
    double z = glm::dot(d, forward_);
    if (depth)
        *depth = z;
    double zs = std::fabs(z) > 1e-12 ? z : 1e-12;
    double x = glm::dot(d, right_) / (zs * tanHalf_ * aspect_);
    double y = glm::dot(d, up_) / (zs * tanHalf_);
    return {(x + 1.0) * 0.5 * width_, (1.0 - y) * 0.5 * height_};
}

glm::dvec3 CameraModel::onScreenPlane(glm::dvec2 pixel, glm::dvec3 point) const
{
    Ray r = ray(pixel);
    double along = glm::dot(point - eye_, forward_) / glm::dot(r.direction, forward_);
    return r.origin + along * r.direction;
}

std::vector<glm::dvec2> projected(const CameraModel& camera, const std::vector<glm::dvec3>& points)
{
    std::vector<glm::dvec2> out;
    out.reserve(points.size());
    for (glm::dvec3 p : points)
        out.push_back(camera.project(p));
    return out;
}

glm::dvec3 rotateY(glm::dvec3 v, double angle)
{
    double c = std::cos(angle), s = std::sin(angle);
    return {c * v.x + s * v.z, v.y, -s * v.x + c * v.z};
}

SketchCamera treeLocalCamera(const SketchCamera& world, glm::dvec3 base, double rotation)
{
    SketchCamera local = world;
    local.position = rotateY(world.position - base, -rotation);
    local.target = rotateY(world.target - base, -rotation);
    return local;
}

bool rayPlane(const Ray& ray, glm::dvec3 point, glm::dvec3 normal, glm::dvec3& hit)
{
    double denom = glm::dot(ray.direction, normal);
    if (std::fabs(denom) < 1e-9)
        return false;
    double t = glm::dot(point - ray.origin, normal) / denom;
    if (t <= 0)
        return false;
    hit = ray.origin + t * ray.direction;
    return true;
}

} // namespace sketch
