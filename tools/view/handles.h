// Direct manipulation of the selected tree's volumes in the window: click a volume's wire frustum to
// select it; drag its handles (a drawn volume's four line end points, a generated volume's four rim
// points) to reshape it, or its centre handle to move it. Every drag is one command (the history
// replaces the command while the drag goes on), so undo, save and replay cover it.
#pragma once

#include "grown/live_forest.h"
#include "view/edit_panel.h"

#include "engine/render_types.h"

#include <glm/vec3.hpp>

#include <optional>
#include <vector>

namespace sylva {

class VolumeHandles {
public:
    // Handles the left button for tree `treeIndex`. Returns true when the mouse went to a handle or a
    // frustum (so the window does not also pick a tree).
    bool update(bool leftDown, float x, float y, float w, float h, const engine::Camera& camera,
                const GrownScene& grown, size_t treeIndex, LiveForest& live, EditUiState& ui);

    void appendOverlay(const GrownScene& grown, size_t treeIndex, const LiveForest& live, const EditUiState& ui,
                       const engine::Camera& camera, std::vector<engine::LineVertex>& out) const;

private:
    bool dragging_ = false;
    int handle_ = -1;              // 0-3 end or rim points, 4 the centre
    glm::vec3 planePoint_{0}, planeNormal_{0, 0, 1}; // world
    glm::vec3 grabWorld_{0};
    std::optional<scene::Volume> start_; // the volume as the drag began
    bool wasDown_ = false;
};

} // namespace sylva
