#include "view/volume_tool.h"

#include "grown/volume_edits.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace sylva {

namespace {

// The drawn lines in tree-local coordinates, with the plane normal turned into the tree's frame.
scene::Lines localLines(const scene::ExpandedTree& tree, const std::vector<glm::vec3>& points, glm::vec3 normal)
{
    scene::Lines lines;
    lines.bottom = {toVec3(worldToTree(tree, points[0])), toVec3(worldToTree(tree, points[1]))};
    lines.top = {toVec3(worldToTree(tree, points[2])), toVec3(worldToTree(tree, points[3]))};
    lines.planeNormal = toVec3(worldDirectionToTree(tree, normal));
    return lines;
}

} // namespace

const char* VolumeTool::name() const
{
    return mode_ == Mode::Stacked ? "draw stacked volume" : "draw independent branch";
}

void VolumeTool::reset()
{
    dragging_ = false;
    attach_.reset();
    points_.clear();
}

const char* VolumeTool::prompt() const
{
    if (mode_ == Mode::Independent && !attach_)
        return "independent branch: click the trunk where it starts";
    return points_.empty() ? "drag the bottom line" : "drag the top line";
}

std::optional<glm::vec3> VolumeTool::onPlane(const PickRay& ray) const
{
    float denom = glm::dot(ray.dir, planeNormal_);
    if (std::fabs(denom) < 1e-6f)
        return std::nullopt;
    float t = glm::dot(planePoint_ - ray.origin, planeNormal_) / denom;
    if (t <= 0)
        return std::nullopt;
    return ray.origin + t * ray.dir;
}

void VolumeTool::pickAttachPoint(const PointerEvent& event, const ToolContext& context)
{
    if (event.leftDown && !dragging_) {
        dragging_ = true;
    } else if (!event.leftDown && dragging_) {
        dragging_ = false;
        if (std::optional<TrunkHit> hit = pickTrunk(context.grown, *context.selected, event.ray)) {
            attach_ = hit->point;
            host_ = hit->volume;
        }
    }
}

void VolumeTool::pointer(const PointerEvent& event, ToolContext& context)
{
    if (!context.selected)
        return;
    const scene::ExpandedTree& tree = context.grown.trees[*context.selected];
    std::optional<scene::Tree> document = documentTree(context.live.document(), tree.id);
    if (!document)
        return;
    if (mode_ == Mode::Independent && !attach_) {
        pickAttachPoint(event, context); // Algorithm 2 starts from a point the user chooses on the trunk
        return;
    }
    if (points_.empty() && !dragging_ && event.leftDown) {
        // The drawing plane: vertical, through the tree's base, facing the camera (docs/growth_model.md).
        glm::vec3 toViewer = -event.camera.forward;
        toViewer.y = 0;
        if (glm::length(toViewer) < 1e-4f)
            return; // looking straight down: no vertical plane faces the camera
        planeNormal_ = glm::normalize(toViewer);
        planePoint_ = attach_ ? treeToWorld(tree, *attach_) : glm::vec3(tree.position);
    }
    std::optional<glm::vec3> p = onPlane(event.ray);
    if (!p)
        return;
    if (event.leftDown) {
        dragStart_ = dragging_ ? dragStart_ : *p;
        dragEnd_ = *p;
        dragging_ = true;
    } else if (dragging_) {
        dragging_ = false;
        dragEnd_ = *p;
        if (std::optional<scene::Command> made = finishLine(context, *document)) {
            context.ui.status = context.live.apply(*made);
            context.report.drawnVolumes++;
        }
    }
}

std::optional<scene::Command> VolumeTool::finishLine(const ToolContext& context, const scene::Tree& documentTree)
{
    if (glm::length(dragEnd_ - dragStart_) < 0.05f)
        return std::nullopt; // a click, not a line
    points_.push_back(dragStart_);
    points_.push_back(dragEnd_);
    if (points_.size() < 4)
        return std::nullopt;
    const scene::ExpandedTree& tree = context.grown.trees[*context.selected];
    scene::Volume v;
    if (mode_ == Mode::Independent && attach_ && !documentTree.volumes.empty()) {
        v.kind = scene::VolumeKind::Independent;
        v.parent = std::clamp(host_, 0, int(documentTree.volumes.size()) - 1);
        v.attach = toVec3(*attach_);
    } else {
        v.kind = scene::VolumeKind::Stacked;
        // A sketched tree may have no volume yet: the first one drawn on it is its root.
        v.parent = documentTree.volumes.empty() ? -1 : stackTop(documentTree);
    }
    if (v.parent >= 0)
        v.params = documentTree.volumes[size_t(v.parent)].params;
    v.shape = localLines(tree, points_, planeNormal_);
    context.report.lastDrawn = points_;
    points_.clear();
    attach_.reset();
    return scene::AddVolume{tree.id, v};
}

void VolumeTool::appendOverlay(const ToolContext& context, const engine::Camera&,
                               std::vector<engine::LineVertex>& out) const
{
    if (!context.selected)
        return;
    const uint32_t drawn = lineColor(1, 1, 0.2f), rubber = lineColor(1, 1, 1), movement = lineColor(1, 0.3f, 1);
    for (size_t i = 0; i + 1 < points_.size(); i += 2) {
        out.push_back({points_[i], drawn});
        out.push_back({points_[i + 1], drawn});
    }
    if (dragging_ && (mode_ == Mode::Stacked || attach_)) {
        out.push_back({dragStart_, rubber});
        out.push_back({dragEnd_, rubber});
    }
    const scene::ExpandedTree& tree = context.grown.trees[*context.selected];
    if (attach_)
        appendCross(treeToWorld(tree, *attach_), 0.3f, movement, out);
    if (mode_ == Mode::Stacked && !tree.spec.volumes.empty())
        appendStackGuide(tree, out);
}

// Fig. 2b: the ray from the volume below through its top centre, and the movement from where the new
// bottom centre will be moved (that top centre) to where it is drawn.
void VolumeTool::appendStackGuide(const scene::ExpandedTree& tree, std::vector<engine::LineVertex>& out) const
{
    const uint32_t ray = lineColor(0.3f, 0.8f, 1), movement = lineColor(1, 0.3f, 1);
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
