#include "view/volume_tool.h"

#include "view/camera.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace sylva {

namespace {

uint32_t rgba(float r, float g, float b, float a)
{
    auto c = [](float v) { return uint32_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
    return c(r) | (c(g) << 8) | (c(b) << 16) | (c(a) << 24);
}

scene::Vec3 toVec3(glm::vec3 p) { return {double(p.x), double(p.y), double(p.z)}; }

// The top of the tree's main stack: the volume a new stacked volume sits on.
int stackTop(const scene::Tree& tree)
{
    int top = 0;
    for (bool found = true; found;) {
        found = false;
        for (size_t v = 0; v < tree.volumes.size(); ++v)
            if (tree.volumes[v].kind == scene::VolumeKind::Stacked && tree.volumes[v].parent == top) {
                top = int(v);
                found = true;
            }
    }
    return top;
}

} // namespace

void VolumeTool::setActive(bool active, Mode mode)
{
    active_ = active;
    mode_ = mode;
    dragging_ = false;
    attach_.reset();
    points_.clear();
}

const char* VolumeTool::prompt() const
{
    if (!active_)
        return "";
    if (mode_ == Mode::Independent && !attach_)
        return "independent branch: click the trunk where it starts";
    return points_.empty() ? "drag the bottom line" : "drag the top line";
}

std::optional<glm::vec3> VolumeTool::onPlane(float x, float y, float w, float h, const engine::Camera& camera) const
{
    glm::vec3 origin, dir;
    viewRay(camera, x, y, w, h, origin, dir);
    float denom = glm::dot(dir, planeNormal_);
    if (std::fabs(denom) < 1e-6f)
        return std::nullopt;
    float t = glm::dot(planePoint_ - origin, planeNormal_) / denom;
    if (t <= 0)
        return std::nullopt;
    return origin + t * dir;
}

std::optional<scene::Command> VolumeTool::update(bool leftDown, float x, float y, float w, float h,
                                                 const engine::Camera& camera, const GrownScene& grown,
                                                 size_t treeIndex, const scene::Tree& documentTree)
{
    if (!active_)
        return std::nullopt;
    const scene::ExpandedTree& tree = grown.trees[treeIndex];
    if (mode_ == Mode::Independent && !attach_) {
        // Algorithm 2 starts from a point the user chooses on the trunk.
        if (leftDown && !dragging_) {
            dragging_ = true;
        } else if (!leftDown && dragging_) {
            dragging_ = false;
            std::optional<TrunkHit> hit = pickTrunk(grown, treeIndex, camera, x, y, w, h);
            if (hit) {
                attach_ = hit->point;
                host_ = hit->volume;
            }
        }
        return std::nullopt;
    }
    if (points_.empty() && !dragging_ && leftDown) {
        // The drawing plane: vertical, through the tree's base, facing the camera (DESIGN.md section 2).
        glm::vec3 toViewer = -camera.forward;
        toViewer.y = 0;
        if (glm::length(toViewer) < 1e-4f)
            return std::nullopt; // looking straight down: no vertical plane faces the camera
        planeNormal_ = glm::normalize(toViewer);
        planePoint_ = attach_ ? treeToWorld(tree, *attach_) : glm::vec3(tree.position);
    }
    std::optional<glm::vec3> p = onPlane(x, y, w, h, camera);
    if (!p)
        return std::nullopt;
    if (leftDown && !dragging_) {
        dragging_ = true;
        dragStart_ = dragEnd_ = *p;
    } else if (leftDown) {
        dragEnd_ = *p;
    } else if (dragging_) {
        dragging_ = false;
        dragEnd_ = *p;
        if (glm::length(dragEnd_ - dragStart_) < 0.05f)
            return std::nullopt; // a click, not a line
        points_.push_back(dragStart_);
        points_.push_back(dragEnd_);
        if (points_.size() == 4) {
            scene::Lines lines;
            lines.bottom = {toVec3(worldToTree(tree, points_[0])), toVec3(worldToTree(tree, points_[1]))};
            lines.top = {toVec3(worldToTree(tree, points_[2])), toVec3(worldToTree(tree, points_[3]))};
            // The plane normal in the tree's frame (a direction: rotate, do not translate or scale).
            glm::vec3 n = glm::normalize(worldToTree(tree, glm::vec3(tree.position) + planeNormal_) -
                                         worldToTree(tree, glm::vec3(tree.position)));
            lines.planeNormal = toVec3(n);
            scene::Volume v;
            if (mode_ == Mode::Independent && attach_) {
                v.kind = scene::VolumeKind::Independent;
                v.parent = std::clamp(host_, 0, int(documentTree.volumes.size()) - 1);
                v.attach = toVec3(*attach_);
            } else {
                v.kind = scene::VolumeKind::Stacked;
                v.parent = stackTop(documentTree);
            }
            v.params = documentTree.volumes[size_t(v.parent)].params;
            v.shape = lines;
            lastDrawn_ = points_;
            points_.clear();
            attach_.reset();
            return scene::AddVolume{tree.id, v};
        }
    }
    return std::nullopt;
}

void VolumeTool::appendOverlay(const GrownScene& grown, size_t treeIndex, std::vector<engine::LineVertex>& out) const
{
    if (!active_)
        return;
    const uint32_t drawn = rgba(1, 1, 0.2f, 1), rubber = rgba(1, 1, 1, 1), ray = rgba(0.3f, 0.8f, 1, 1),
                   movement = rgba(1, 0.3f, 1, 1);
    for (size_t i = 0; i + 1 < points_.size(); i += 2) {
        out.push_back({points_[i], drawn});
        out.push_back({points_[i + 1], drawn});
    }
    if (dragging_) {
        out.push_back({dragStart_, rubber});
        out.push_back({dragEnd_, rubber});
    }
    const scene::ExpandedTree& tree = grown.trees[treeIndex];
    if (attach_) {
        // The attach point as a small cross.
        glm::vec3 a = treeToWorld(tree, *attach_);
        for (glm::vec3 axis : {glm::vec3(0.3f, 0, 0), glm::vec3(0, 0.3f, 0), glm::vec3(0, 0, 0.3f)}) {
            out.push_back({a - axis, movement});
            out.push_back({a + axis, movement});
        }
    }
    if (mode_ == Mode::Independent || tree.spec.volumes.empty())
        return;
    // Fig. 2b: the ray from the volume below through its top centre, and the movement from where the
    // new bottom centre will be moved (that top centre) to where it is drawn.
    int top = 0;
    for (size_t v = 1; v < tree.spec.volumes.size(); ++v)
        if (tree.spec.volumes[v].kind == growth::VolumeKind::Stacked)
            top = int(v);
    const growth::Volume& below = tree.spec.volumes[size_t(top)];
    glm::vec3 cb = treeToWorld(tree, below.cb), ct = treeToWorld(tree, below.ct);
    out.push_back({cb, ray});
    out.push_back({ct + (ct - cb) * 0.5f, ray});
    glm::vec3 bottomMid;
    if (points_.size() >= 2)
        bottomMid = 0.5f * (points_[0] + points_[1]);
    else if (dragging_)
        bottomMid = 0.5f * (dragStart_ + dragEnd_);
    else
        return;
    out.push_back({ct, movement});
    out.push_back({bottomMid, movement});
}

} // namespace sylva
