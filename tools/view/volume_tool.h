// The paper's volume drawing tools (Kim 2013, Sec. 3.2, Fig. 2-3): press-drag-release draws a volume's
// bottom diameter, a second drag its top, on the vertical plane through the selected tree's base that
// faces the camera. A stacked volume goes on the top of the tree's stack, in the drawn (lines) form,
// so loading derives its internal volume and slope force, and stacking its alignment and offset force.
// While drawing, the lines, the alignment ray of the volume below and the movement vector that gives
// e_g (Fig. 2b) are shown. The independent-branch tool (Algorithm 2) first takes a click on the trunk
// for where the volume attaches; the drawing plane then passes through that point.
#pragma once

#include "view/interaction_tool.h"

#include "growth/scene/edit_command.h"

#include <glm/vec3.hpp>

#include <optional>
#include <vector>

namespace sylva {

class VolumeTool final : public InteractionTool {
public:
    enum class Mode {
        Stacked,     // the new volume is stacked on the top of the tree's stack
        Independent, // click the trunk first; the new volume grows its own sub-trunk from there
    };
    explicit VolumeTool(Mode mode) : mode_(mode) {}

    const char* name() const override;
    const char* prompt() const override;
    void reset() override;
    void pointer(const PointerEvent& event, ToolContext& context) override;
    void appendOverlay(const ToolContext& context, const engine::Camera& camera,
                       std::vector<engine::LineVertex>& out) const override;

private:
    // Independent mode: a click on the trunk picks the attach point.
    void pickAttachPoint(const PointerEvent& event, const ToolContext& context);
    // A finished line; the second one makes the volume.
    std::optional<scene::Command> finishLine(const ToolContext& context, const scene::Tree& documentTree);
    std::optional<glm::vec3> onPlane(const PickRay& ray) const;
    void appendStackGuide(const scene::ExpandedTree& tree, std::vector<engine::LineVertex>& out) const;

    Mode mode_;
    std::optional<glm::vec3> attach_; // Independent: the picked trunk point, tree-local
    int host_ = 0;                    // Independent: the volume whose trunk it is
    bool dragging_ = false;
    glm::vec3 planePoint_{0}, planeNormal_{0, 0, 1}; // world; the normal points toward the viewer
    std::vector<glm::vec3> points_;                  // world end points drawn so far (0, 2 or 4)
    glm::vec3 dragStart_{0}, dragEnd_{0};
};

} // namespace sylva
