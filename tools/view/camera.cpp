#include "view/camera.h"

#include "grown/render_scene.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace sylva {

namespace {

constexpr float kPitchLimit = 1.55f;
constexpr float kLookRadiansPerPixel = 0.004f;

glm::vec3 toLocal(const scene::ExpandedTree& t, glm::vec3 p)
{
    // Inverse of treeToWorld: translate, rotate by -rotation about +Y, unscale.
    p -= glm::vec3(t.position);
    float c = std::cos(t.rotation), s = std::sin(t.rotation);
    return glm::vec3(c * p.x - s * p.z, p.y, s * p.x + c * p.z) / t.scale;
}

glm::vec3 toLocalDirection(const scene::ExpandedTree& t, glm::vec3 d)
{
    float c = std::cos(t.rotation), s = std::sin(t.rotation);
    return glm::vec3(c * d.x - s * d.z, d.y, s * d.x + c * d.z) / t.scale;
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
            glm::vec3 p0 = (n - 1)->position, p1 = n->position;
            // Closest points between the ray and the segment.
            glm::vec3 u = dir, v = p1 - p0, w = origin - p0;
            float a = glm::dot(u, u), bb = glm::dot(u, v), c = glm::dot(v, v), d = glm::dot(u, w), e = glm::dot(v, w);
            float denom = a * c - bb * bb;
            float s = denom > 1e-9f ? std::clamp((bb * e - c * d) / denom, 0.0f, INFINITY) : 0.0f;
            float t = c > 1e-9f ? std::clamp((bb * s + e) / c, 0.0f, 1.0f) : 0.0f;
            glm::vec3 gap = (origin + s * u) - (p0 + t * v);
            if (glm::length(gap) < n->radius + reach && (!best || s < *best))
                best = s;
        }
    return best;
}

} // namespace

glm::vec3 worldToTree(const scene::ExpandedTree& t, glm::vec3 p) { return toLocal(t, p); }

glm::vec3 treeToWorld(const scene::ExpandedTree& t, glm::vec3 p)
{
    p *= t.scale;
    float c = std::cos(t.rotation), s = std::sin(t.rotation);
    return glm::vec3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z) + glm::vec3(t.position);
}

void viewRay(const engine::Camera& camera, float x, float y, float w, float h, glm::vec3& origin, glm::vec3& dir)
{
    glm::mat4 inv = glm::inverse(engine::Renderer::viewProjection(camera, w / std::max(h, 1.0f)));
    glm::vec2 ndc(2.0f * x / w - 1.0f, 2.0f * y / h - 1.0f);
    glm::vec4 nearPoint = inv * glm::vec4(ndc, 0.0f, 1.0f), farPoint = inv * glm::vec4(ndc, 1.0f, 1.0f);
    origin = glm::vec3(nearPoint) / nearPoint.w;
    dir = glm::normalize(glm::vec3(farPoint) / farPoint.w - origin);
}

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
    glm::vec3 right = glm::normalize(glm::cross(camera_.forward, glm::vec3(0, 1, 0)));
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

Bounds treeBounds(const GrownScene& grown, uint32_t i)
{
    const scene::ExpandedTree& t = grown.trees[i];
    const growth::TreeResult& r = grown.results[grown.resultOfTree[i]];
    Bounds b{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
    float c = std::cos(t.rotation), s = std::sin(t.rotation);
    for (int k = 0; k < 8; ++k) {
        glm::vec3 p((k & 1) ? r.boundsMax.x : r.boundsMin.x, (k & 2) ? r.boundsMax.y : r.boundsMin.y,
                    (k & 4) ? r.boundsMax.z : r.boundsMin.z);
        p *= t.scale;
        p = glm::vec3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z) + glm::vec3(t.position);
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    }
    return b;
}

std::optional<uint32_t> pickTree(const GrownScene& grown, const engine::Camera& camera, float x, float y, float w,
                                 float h)
{
    glm::vec3 origin, dir;
    viewRay(camera, x, y, w, h, origin, dir);

    std::optional<uint32_t> best;
    float bestT = INFINITY;
    for (uint32_t i = 0; i < grown.trees.size(); ++i) {
        const scene::ExpandedTree& t = grown.trees[i];
        const growth::TreeResult& r = grown.results[grown.resultOfTree[i]];
        glm::vec3 o = toLocal(t, origin), d = toLocalDirection(t, dir);
        float dl = glm::length(d);
        d /= dl;
        std::optional<float> box = hitBox(o, d, r.boundsMin, r.boundsMax);
        if (!box || *box / dl * 1.0f > bestT)
            continue;
        std::optional<float> hit = hitSkeleton(r.skeleton, o, d, 0.25f);
        if (hit && *hit / dl < bestT) {
            bestT = *hit / dl;
            best = i;
        }
    }
    return best;
}

std::optional<TrunkHit> pickTrunk(const GrownScene& grown, size_t tree, const engine::Camera& camera, float x, float y,
                                  float w, float h)
{
    glm::vec3 origin, dir;
    viewRay(camera, x, y, w, h, origin, dir);
    const scene::ExpandedTree& t = grown.trees[tree];
    const growth::Skeleton& sk = grown.results[grown.resultOfTree[tree]].skeleton;
    glm::vec3 o = toLocal(t, origin), d = glm::normalize(toLocalDirection(t, dir));
    std::optional<TrunkHit> best;
    float bestGap = INFINITY;
    for (const growth::Branch& b : sk.branches) {
        if (!b.trunk)
            continue;
        for (const growth::Node* n = sk.begin(b) + 1; n < sk.end(b); ++n) {
            glm::vec3 p0 = (n - 1)->position, v = n->position - p0, wv = o - p0;
            float a = glm::dot(d, d), bb = glm::dot(d, v), c = glm::dot(v, v), dd = glm::dot(d, wv), e = glm::dot(v, wv);
            float denom = a * c - bb * bb;
            float s = denom > 1e-9f ? std::max((bb * e - c * dd) / denom, 0.0f) : 0.0f;
            float u = c > 1e-9f ? std::clamp((bb * s + e) / c, 0.0f, 1.0f) : 0.0f;
            float gap = glm::length((o + s * d) - (p0 + u * v));
            // Within the bark plus 14 pixels at that distance, the nearest wins.
            float pixel = 2.0f * std::tan(0.5f * camera.fovY) * s / std::max(h, 1.0f);
            if (gap < n->radius + 14.0f * pixel && gap < bestGap) {
                bestGap = gap;
                best = TrunkHit{p0 + u * v, b.volume};
            }
        }
    }
    return best;
}

void uploadInstances(const GrownScene& grown, engine::Renderer& renderer, std::optional<uint32_t> selected)
{
    std::vector<engine::TreeInstanceDesc> instances = sceneInstances(grown);
    if (selected)
        instances[*selected].highlighted = true;
    renderer.setInstances(instances);
}

void drawPanel(const GrownScene& grown, const engine::Device& device, const engine::FrameStats& stats, double frameMs,
               const FlyCamera& camera, std::optional<uint32_t> selected)
{
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(380, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("Sylva");
    ImGui::Text("%s", grown.path.c_str());
    ImGui::Text("device: %s", device.name.c_str());
    ImGui::Text("frame: %.2f ms (%.1f fps)", frameMs, frameMs > 0 ? 1000.0 / frameMs : 0.0);
    ImGui::Text("trees: %zu (%zu distinct meshes), grown in %.3f s", grown.trees.size(), grown.results.size(),
                grown.growSeconds);
    ImGui::Text("triangles: %llu, draw calls: %u", (unsigned long long)stats.triangles, stats.drawCalls);
    const engine::Camera& c = camera.camera();
    ImGui::Text("camera: (%.1f, %.1f, %.1f), speed %.1f m/s", c.position.x, c.position.y, c.position.z, camera.speed());
    ImGui::Separator();
    if (!selected) {
        ImGui::TextDisabled("click a tree to select it");
    } else {
        const scene::ExpandedTree& t = grown.trees[*selected];
        growth::TreeStats s = growth::statsOf(grown.results[grown.resultOfTree[*selected]]);
        ImGui::Text("tree %u (%s)", t.id, t.species.empty() ? "hand-made" : t.species.c_str());
        ImGui::Text("%zu branches, %zu leaves, %zu triangles", s.branches, s.leaves, s.triangles);
        for (size_t v = 0; v < t.spec.volumes.size(); ++v) {
            const growth::Volume& vol = t.spec.volumes[v];
            ImGui::PushID(int(v));
            if (ImGui::TreeNodeEx("volume", ImGuiTreeNodeFlags_DefaultOpen, "volume %zu: %s%s", v,
                                  vol.kind == growth::VolumeKind::Stacked ? "stacked" : "independent",
                                  vol.parent >= 0 ? (" on " + std::to_string(vol.parent)).c_str() : "")) {
                ImGui::Text("bottom (%.2f, %.2f, %.2f) width %.2f m", vol.cb.x, vol.cb.y, vol.cb.z, vol.wb);
                ImGui::Text("top    (%.2f, %.2f, %.2f) width %.2f m", vol.ct.x, vol.ct.y, vol.ct.z, vol.wt);
                ImGui::Text("height %.2f m, buds %d-%d / %d-%d", vol.height, vol.params.firstBuds.min,
                            vol.params.firstBuds.max, vol.params.secondBuds.min, vol.params.secondBuds.max);
                ImGui::Text("gravitropism %.2f, phototropism %.2f", vol.params.gravitropism, vol.params.phototropism);
                ImGui::TreePop();
            }
            ImGui::PopID();
        }
    }
    ImGui::End();
}

} // namespace sylva
