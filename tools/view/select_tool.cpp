#include "view/select_tool.h"

#include "grown/volume_edits.h"

#include "engine/look_at.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace sylva {

namespace {

constexpr float kHandlePixels = 10.0f; // how close a press must come to a handle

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

glm::vec3 viewerRightInTree(const scene::ExpandedTree& t, const engine::Camera& camera)
{
    return worldDirectionToTree(t, engine::viewAxes(camera.forward, camera.up).right);
}

// The command that puts handle `handle` of volume `v` (as the drag began) at tree-local `local`.
scene::Command dragCommand(uint32_t tree, int index, const scene::Volume& v, int handle, glm::vec3 local,
                           glm::vec3 deltaLocal)
{
    if (handle == 4)
        return scene::MoveVolume{tree, index, toVec3(deltaLocal)};
    if (std::holds_alternative<scene::Lines>(v.shape)) {
        scene::SetVolume c{tree, index, v.shape};
        scene::Lines& l = std::get<scene::Lines>(c.shape);
        scene::Vec3& p = handle < 2 ? l.bottom[size_t(handle)] : l.top[size_t(handle - 2)];
        p = toVec3(local);
        return c;
    }
    const scene::Frustum f = std::get<scene::Frustum>(v.shape);
    double width = 2.0 * glm::length(local - toGlm(handle < 2 ? f.cb : f.ct));
    return reshapeVolume(tree, index, v, handle < 2 ? width : f.wb, handle < 2 ? f.wt : width, f.ct);
}

} // namespace

void SelectTool::reset()
{
    dragging_ = false;
    applied_ = false;
    handle_ = -1;
    start_.reset();
}

void SelectTool::pointer(const PointerEvent& event, ToolContext& context)
{
    if (context.selected && context.overlaysVisible) {
        const scene::ExpandedTree& t = context.grown.trees[*context.selected];
        std::optional<scene::Tree> tree = documentTree(context.live.document(), t.id);
        if (tree && !tree->volumes.empty()) {
            context.ui.volume = std::clamp(context.ui.volume, 0, int(tree->volumes.size()) - 1);
            if (event.leftPressed && press(event, context, *tree))
                return;
            if (dragging_) {
                drag(event, context);
                return;
            }
        }
    }
    if (event.leftPressed)
        context.selected = pickTree(context.grown, event.ray);
}

bool SelectTool::press(const PointerEvent& event, ToolContext& context, const scene::Tree& tree)
{
    const scene::ExpandedTree& t = context.grown.trees[*context.selected];
    const scene::Volume& volume = tree.volumes[size_t(context.ui.volume)];
    std::vector<glm::vec3> points = handlePoints(volume, viewerRightInTree(t, event.camera));
    for (int k = 0; k < int(points.size()); ++k) {
        glm::vec3 world = treeToWorld(t, points[size_t(k)]);
        std::optional<glm::vec2> pixel = projectToWindow(event.camera, event.windowSize, world);
        if (pixel && glm::length(*pixel - event.position) < kHandlePixels) {
            dragging_ = true;
            applied_ = false;
            handle_ = k;
            start_ = volume;
            grabWorld_ = world;
            planeNormal_ = glm::normalize(-event.camera.forward);
            planePoint_ = world;
            context.ui.activeWidget = 0;
            return true;
        }
    }
    std::optional<int> hit = pickVolume(context.grown, *context.selected, event.ray);
    if (hit && *hit < int(tree.volumes.size()) && *hit != context.ui.volume) {
        context.ui.volume = *hit;
        return true;
    }
    return false;
}

// The handle follows the pointer on the plane through where it was grabbed, facing the camera.
void SelectTool::drag(const PointerEvent& event, ToolContext& context)
{
    if (!event.leftDown) {
        reset();
        return;
    }
    float denom = glm::dot(event.ray.dir, planeNormal_);
    if (std::fabs(denom) < 1e-6f || !start_)
        return;
    const scene::ExpandedTree& t = context.grown.trees[*context.selected];
    glm::vec3 world = event.ray.origin + event.ray.dir * (glm::dot(planePoint_ - event.ray.origin, planeNormal_) / denom);
    glm::vec3 local = worldToTree(t, world);
    scene::Command command =
        dragCommand(t.id, context.ui.volume, *start_, handle_, local, local - worldToTree(t, grabWorld_));
    // Replace the drag's previous command: one drag, one undo step.
    std::string error = context.live.apply(command, applied_);
    applied_ = applied_ || error.empty();
    if (!error.empty())
        context.ui.status = error;
}

void SelectTool::appendOverlay(const ToolContext& context, const engine::Camera& camera,
                               std::vector<engine::LineVertex>& out) const
{
    if (!context.selected)
        return;
    const scene::ExpandedTree& t = context.grown.trees[*context.selected];
    std::optional<scene::Tree> tree = documentTree(context.live.document(), t.id);
    const int volume = context.ui.volume;
    if (!tree || volume < 0 || volume >= int(tree->volumes.size()))
        return;
    std::vector<glm::vec3> points = handlePoints(tree->volumes[size_t(volume)], viewerRightInTree(t, camera));
    float size = 0.04f * glm::length(glm::vec3(t.position) - camera.position) / 10.0f + 0.05f;
    for (size_t k = 0; k < points.size(); ++k) {
        uint32_t color = k == 4 ? lineColor(0.3f, 0.9f, 1) : lineColor(1, 1, 1);
        if (dragging_ && int(k) == handle_)
            color = lineColor(1, 0.4f, 0.1f);
        appendCross(treeToWorld(t, points[k]), size, color, out);
    }
}

} // namespace sylva
