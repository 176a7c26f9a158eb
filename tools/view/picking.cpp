#include "view/picking.h"

#include "engine/renderer.h"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>

namespace sylva {

namespace {

// Closest approach of a ray (unit dir) to the segment p0..p1: the distance s along the ray, the
// segment parameter u in [0, 1], and the gap between the two closest points.
struct Approach {
    float s = 0, u = 0, gap = 0;
};

Approach closestApproach(glm::vec3 origin, glm::vec3 dir, glm::vec3 p0, glm::vec3 p1)
{
    glm::vec3 v = p1 - p0, w = origin - p0;
    float a = glm::dot(dir, dir), b = glm::dot(dir, v), c = glm::dot(v, v), d = glm::dot(dir, w), e = glm::dot(v, w);
    float denom = a * c - b * b;
    Approach r;
    r.s = denom > 1e-9f ? std::max((b * e - c * d) / denom, 0.0f) : 0.0f;
    r.u = c > 1e-9f ? std::clamp((b * r.s + e) / c, 0.0f, 1.0f) : 0.0f;
    r.gap = glm::length((origin + r.s * dir) - (p0 + r.u * v));
    return r;
}

// Ray against an axis-aligned box: the entry distance, or nothing.
std::optional<float> hitBox(glm::vec3 origin, glm::vec3 dir, glm::vec3 lo, glm::vec3 hi)
{
    float t0 = 0, t1 = INFINITY;
    for (int k = 0; k < 3; ++k) {
        float inv = 1.0f / dir[k];
        float a = (lo[k] - origin[k]) * inv, b = (hi[k] - origin[k]) * inv;
        if (a > b)
            std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
        if (t0 > t1)
            return std::nullopt;
    }
    return t0;
}

// Nearest approach of the ray to the tree's branches: the ray distance where it passes within the
// branch radius plus a reach (leaves and a forgiving click), or nothing.
std::optional<float> hitSkeleton(const growth::Skeleton& sk, glm::vec3 origin, glm::vec3 dir, float reach)
{
    std::optional<float> best;
    for (const growth::Branch& b : sk.branches)
        for (const growth::Node* n = sk.begin(b) + 1; n < sk.end(b); ++n) {
            Approach a = closestApproach(origin, dir, (n - 1)->position, n->position);
            if (a.gap < n->radius + reach && (!best || a.s < *best))
                best = a.s;
        }
    return best;
}

// Rotation of tree t about +Y applied to a vector, or its inverse.
glm::vec3 rotateY(const scene::ExpandedTree& t, glm::vec3 p, float sign)
{
    float c = std::cos(t.rotation), s = sign * std::sin(t.rotation);
    return glm::vec3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z);
}

} // namespace

PickRay viewRay(const engine::Camera& camera, glm::vec2 pixel, glm::vec2 size)
{
    glm::mat4 inv = glm::inverse(engine::Renderer::viewProjection(camera, size.x / std::max(size.y, 1.0f)));
    glm::vec2 ndc(2.0f * pixel.x / size.x - 1.0f, 2.0f * pixel.y / size.y - 1.0f);
    glm::vec4 nearPoint = inv * glm::vec4(ndc, 0.0f, 1.0f), farPoint = inv * glm::vec4(ndc, 1.0f, 1.0f);
    PickRay ray;
    ray.origin = glm::vec3(nearPoint) / nearPoint.w;
    ray.dir = glm::normalize(glm::vec3(farPoint) / farPoint.w - ray.origin);
    ray.radiansPerPixel = 2.0f * std::tan(0.5f * camera.fovY) / std::max(size.y, 1.0f);
    return ray;
}

std::optional<glm::vec2> projectToWindow(const engine::Camera& camera, glm::vec2 size, glm::vec3 world)
{
    glm::vec4 c = engine::Renderer::viewProjection(camera, size.x / std::max(size.y, 1.0f)) * glm::vec4(world, 1.0f);
    if (c.w <= 1e-4f)
        return std::nullopt;
    return glm::vec2((c.x / c.w + 1.0f) * 0.5f * size.x, (c.y / c.w + 1.0f) * 0.5f * size.y);
}

glm::vec3 worldToTree(const scene::ExpandedTree& t, glm::vec3 p)
{
    return rotateY(t, p - glm::vec3(t.position), -1.0f) / t.scale;
}

glm::vec3 treeToWorld(const scene::ExpandedTree& t, glm::vec3 p)
{
    return rotateY(t, p * t.scale, 1.0f) + glm::vec3(t.position);
}

glm::vec3 worldDirectionToTree(const scene::ExpandedTree& t, glm::vec3 d)
{
    return glm::normalize(rotateY(t, d, -1.0f));
}

Bounds treeBounds(const GrownScene& grown, uint32_t i)
{
    const scene::ExpandedTree& t = grown.trees[i];
    const growth::TreeResult& r = grown.results[grown.resultOfTree[i]];
    Bounds b{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
    for (int k = 0; k < 8; ++k) {
        glm::vec3 p((k & 1) ? r.boundsMax.x : r.boundsMin.x, (k & 2) ? r.boundsMax.y : r.boundsMin.y,
                    (k & 4) ? r.boundsMax.z : r.boundsMin.z);
        p = treeToWorld(t, p);
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    }
    return b;
}

std::optional<uint32_t> pickTree(const GrownScene& grown, const PickRay& ray)
{
    std::optional<uint32_t> best;
    float bestT = INFINITY;
    for (uint32_t i = 0; i < grown.trees.size(); ++i) {
        const scene::ExpandedTree& t = grown.trees[i];
        const growth::TreeResult& r = grown.results[grown.resultOfTree[i]];
        // Tree-local distances are world distances divided by the tree's scale.
        glm::vec3 o = worldToTree(t, ray.origin), d = worldDirectionToTree(t, ray.dir);
        std::optional<float> box = hitBox(o, d, r.boundsMin, r.boundsMax);
        if (!box || *box * t.scale > bestT)
            continue;
        std::optional<float> hit = hitSkeleton(r.skeleton, o, d, 0.25f);
        if (hit && *hit * t.scale < bestT) {
            bestT = *hit * t.scale;
            best = i;
        }
    }
    return best;
}

std::optional<TrunkHit> pickTrunk(const GrownScene& grown, size_t tree, const PickRay& ray)
{
    const scene::ExpandedTree& t = grown.trees[tree];
    const growth::Skeleton& sk = grown.results[grown.resultOfTree[tree]].skeleton;
    glm::vec3 o = worldToTree(t, ray.origin), d = worldDirectionToTree(t, ray.dir);
    std::optional<TrunkHit> best;
    float bestGap = INFINITY;
    for (const growth::Branch& b : sk.branches) {
        if (!b.trunk)
            continue;
        for (const growth::Node* n = sk.begin(b) + 1; n < sk.end(b); ++n) {
            glm::vec3 p0 = (n - 1)->position;
            Approach a = closestApproach(o, d, p0, n->position);
            if (a.gap < n->radius + 14.0f * ray.radiansPerPixel * a.s && a.gap < bestGap) {
                bestGap = a.gap;
                best = TrunkHit{p0 + a.u * (n->position - p0), b.volume};
            }
        }
    }
    return best;
}

std::optional<int> pickVolume(const GrownScene& grown, size_t tree, const PickRay& ray)
{
    const scene::ExpandedTree& t = grown.trees[tree];
    glm::vec3 o = worldToTree(t, ray.origin), d = worldDirectionToTree(t, ray.dir);
    std::optional<int> best;
    float bestScore = 1.0f;
    for (size_t v = 0; v < t.spec.volumes.size(); ++v) {
        const growth::Volume& vol = t.spec.volumes[v];
        Approach a = closestApproach(o, d, vol.cb, vol.ct);
        float score = a.gap / std::max(growth::radiusAt(vol, a.u), 0.05f);
        if (score < bestScore) {
            bestScore = score;
            best = int(v);
        }
    }
    return best;
}

} // namespace sylva
