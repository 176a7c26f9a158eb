// The window's default tool: a click selects a tree; on the selected tree, a click on a volume's wire
// frustum selects that volume, and its handles (a drawn volume's four line end points, a generated
// volume's four rim points, the centre) drag to reshape or move it. Every drag is one command (the
// history replaces the command while the drag goes on), so undo, save and replay cover it.
#pragma once

#include "view/interaction_tool.h"

#include "growth/scene/scene.h"

#include <glm/vec3.hpp>

#include <optional>

namespace sylva {

class SelectTool final : public InteractionTool {
public:
    const char* name() const override { return "select"; }
    bool needsSelection() const override { return false; }
    void reset() override;
    void pointer(const PointerEvent& event, ToolContext& context) override;
    void appendOverlay(const ToolContext& context, const engine::Camera& camera,
                       std::vector<engine::LineVertex>& out) const override;

private:
    // The press went to a handle (a drag starts) or a frustum (its volume is selected).
    bool press(const PointerEvent& event, ToolContext& context, const scene::Tree& tree);
    void drag(const PointerEvent& event, ToolContext& context);

    bool dragging_ = false;
    bool applied_ = false;                           // the drag has a command in the history to replace
    int handle_ = -1;                                // 0-3 end or rim points, 4 the centre
    glm::vec3 planePoint_{0}, planeNormal_{0, 0, 1}; // world
    glm::vec3 grabWorld_{0};
    std::optional<scene::Volume> start_; // the volume as the drag began
};

} // namespace sylva
