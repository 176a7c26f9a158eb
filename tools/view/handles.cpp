#include "view/handles.h"

#include "view/camera.h"
#include "grown/volume_edits.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace sylva {

namespace {

constexpr float kHandlePixels = 10.0f; // how close a press must come to a handle

glm::vec3 toGlm(const scene::Vec3& v) { return glm::vec3(float(v[0]), float(v[1]), float(v[2])); }
scene::Vec3 toVec3(glm::vec3 p) { return {double(p.x), double(p.y), double(p.z)}; }

uint32_t rgba(float r, float g, float b)
{
    auto c = [](float v) { return uint32_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
    return c(r) | (c(g) << 8) | (c(b) << 16) | (255u << 24);
}

// Tree-local handle points: the four end or rim points, then the centre. Rim points of a generated
// volume lie across its axis, toward the viewer's right.
std::vector<glm::vec3> handlePoints(const scene::Volume& v, glm::vec3 viewerRightLocal)
{
    if (const scene::Lines* l = std::get_if<scene::Lines>(&v.shape)) {
        std::vector<glm::vec3> p = {toGlm(l->bottom[0]), toGlm(l->bottom[1]), toGlm(l->top[0]), toGlm(l->top[1])};
        p.push_back(0.25f * (p[0] + p[1] + p[2] + p[3]));
        return p;
    }
    const scene::Frustum& f = std::get<scene::Frustum>(v.shape);
    glm::vec3 cb = toGlm(f.cb), ct = toGlm(f.ct);
    glm::vec3 axis = glm::normalize(ct - cb);
    glm::vec3 side = viewerRightLocal - glm::dot(viewerRightLocal, axis) * axis;
    side = glm::length(side) > 1e-4f ? glm::normalize(side) : glm::vec3(1, 0, 0);
    float rb = 0.5f * float(f.wb), rt = 0.5f * float(f.wt);
    return {cb - side * rb, cb + side * rb, ct - side * rt, ct + side * rt, 0.5f * (cb + ct)};
}

bool project(const engine::Camera& camera, float w, float h, glm::vec3 world, glm::vec2& pixel)
{
    glm::vec4 c = engine::Renderer::viewProjection(camera, w / std::max(h, 1.0f)) * glm::vec4(world, 1.0f);
    if (c.w <= 1e-4f)
        return false;
    pixel = glm::vec2((c.x / c.w + 1.0f) * 0.5f * w, (c.y / c.w + 1.0f) * 0.5f * h);
    return true;
}

glm::vec3 viewerRightInTree(const scene::ExpandedTree& t, const engine::Camera& camera)
{
    glm::vec3 right = glm::normalize(glm::cross(camera.forward, camera.up));
    glm::vec3 base(t.position);
    return glm::normalize(worldToTree(t, base + right) - worldToTree(t, base));
}

} // namespace

bool VolumeHandles::update(bool leftDown, float x, float y, float w, float h, const engine::Camera& camera,
                           const GrownScene& grown, size_t treeIndex, LiveForest& live, EditUiState& ui)
{
    const scene::ExpandedTree& t = grown.trees[treeIndex];
    const bool pressed = leftDown && !wasDown_;
    wasDown_ = leftDown;
    std::optional<scene::Tree> tree = documentTree(live.document(), t.id);
    if (!tree || tree->volumes.empty())
        return false;
    ui.volume = std::clamp(ui.volume, 0, int(tree->volumes.size()) - 1);
    const glm::vec3 rightLocal = viewerRightInTree(t, camera);

    if (pressed) {
        // A handle of the selected volume?
        std::vector<glm::vec3> points = handlePoints(tree->volumes[size_t(ui.volume)], rightLocal);
        for (int k = 0; k < int(points.size()); ++k) {
            glm::vec2 pixel;
            glm::vec3 world = treeToWorld(t, points[size_t(k)]);
            if (project(camera, w, h, world, pixel) && glm::length(pixel - glm::vec2(x, y)) < kHandlePixels) {
                dragging_ = true;
                handle_ = k;
                start_ = tree->volumes[size_t(ui.volume)];
                grabWorld_ = world;
                glm::vec3 n = -camera.forward;
                planeNormal_ = glm::normalize(n);
                planePoint_ = world;
                ui.activeWidget = 0;
                return true;
            }
        }
        // Otherwise a click on a volume's frustum selects it: the volume whose axis the view ray passes
        // nearest, relative to its radius there, within its wall.
        glm::vec3 origin, dir;
        viewRay(camera, x, y, w, h, origin, dir);
        glm::vec3 o = worldToTree(t, origin), d = glm::normalize(worldToTree(t, origin + dir) - o);
        int best = -1;
        float bestScore = 1.0f;
        for (size_t v = 0; v < t.spec.volumes.size() && v < tree->volumes.size(); ++v) {
            const growth::Volume& vol = t.spec.volumes[v];
            glm::vec3 axis = vol.ct - vol.cb, wv = o - vol.cb;
            float a = glm::dot(d, d), b = glm::dot(d, axis), c = glm::dot(axis, axis), dd = glm::dot(d, wv),
                  e = glm::dot(axis, wv);
            float denom = a * c - b * b;
            float s = denom > 1e-9f ? std::max((b * e - c * dd) / denom, 0.0f) : 0.0f;
            float u = c > 1e-9f ? std::clamp((b * s + e) / c, 0.0f, 1.0f) : 0.0f;
            float gap = glm::length((o + s * d) - (vol.cb + u * axis));
            float score = gap / std::max(growth::radiusAt(vol, u), 0.05f);
            if (score < bestScore) {
                bestScore = score;
                best = int(v);
            }
        }
        if (best >= 0 && best != ui.volume) {
            ui.volume = best;
            return true;
        }
        return false;
    }
    if (!dragging_)
        return false;
    if (!leftDown) {
        dragging_ = false;
        start_.reset();
        return true;
    }

    // Drag: the handle follows the cursor on the plane through where it was grabbed, facing the camera.
    glm::vec3 origin, dir;
    viewRay(camera, x, y, w, h, origin, dir);
    float denom = glm::dot(dir, planeNormal_);
    if (std::fabs(denom) < 1e-6f || !start_)
        return true;
    glm::vec3 world = origin + dir * (glm::dot(planePoint_ - origin, planeNormal_) / denom);
    glm::vec3 local = worldToTree(t, world);
    glm::vec3 deltaLocal = local - worldToTree(t, grabWorld_);
    const scene::Volume& v = *start_;
    scene::Command command;
    if (handle_ == 4) {
        command = scene::MoveVolume{t.id, ui.volume, toVec3(deltaLocal)};
    } else if (std::holds_alternative<scene::Lines>(v.shape)) {
        scene::SetVolume c{t.id, ui.volume, v.shape};
        scene::Lines& l = std::get<scene::Lines>(c.shape);
        scene::Vec3& p = handle_ < 2 ? l.bottom[size_t(handle_)] : l.top[size_t(handle_ - 2)];
        p = toVec3(local);
        command = c;
    } else {
        scene::Frustum f = std::get<scene::Frustum>(v.shape);
        glm::vec3 centre = toGlm(handle_ < 2 ? f.cb : f.ct);
        double width = 2.0 * glm::length(local - centre);
        command = reshapeVolume(t.id, ui.volume, v, handle_ < 2 ? width : f.wb, handle_ < 2 ? f.wt : width, f.ct);
    }
    // Replace the drag's previous command: one drag, one undo step.
    std::string error = live.apply(command, ui.activeWidget == 0xffffffffu);
    ui.activeWidget = 0xffffffffu;
    if (!error.empty())
        ui.status = error;
    return true;
}

void VolumeHandles::appendOverlay(const GrownScene& grown, size_t treeIndex, const LiveForest& live,
                                  const EditUiState& ui, const engine::Camera& camera,
                                  std::vector<engine::LineVertex>& out) const
{
    const scene::ExpandedTree& t = grown.trees[treeIndex];
    std::optional<scene::Tree> tree = documentTree(live.document(), t.id);
    if (!tree || ui.volume < 0 || ui.volume >= int(tree->volumes.size()))
        return;
    std::vector<glm::vec3> points = handlePoints(tree->volumes[size_t(ui.volume)], viewerRightInTree(t, camera));
    float size = 0.04f * glm::length(glm::vec3(t.position) - camera.position) / 10.0f + 0.05f;
    for (size_t k = 0; k < points.size(); ++k) {
        glm::vec3 p = treeToWorld(t, points[k]);
        uint32_t color = k == 4 ? rgba(0.3f, 0.9f, 1) : rgba(1, 1, 1);
        if (dragging_ && int(k) == handle_)
            color = rgba(1, 0.4f, 0.1f);
        for (glm::vec3 axis : {glm::vec3(size, 0, 0), glm::vec3(0, size, 0), glm::vec3(0, 0, size)}) {
            out.push_back({p - axis, color});
            out.push_back({p + axis, color});
        }
    }
}

} // namespace sylva
