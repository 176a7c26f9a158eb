// The window's volume tool (Kim 2013, Sec. 3.2, Fig. 2-3): press-drag-release draws a volume's bottom
// diameter, a second drag its top, on the vertical plane through the selected tree's base that faces
// the camera. The new volume is stacked on the top of the tree's stack, in the drawn (lines) form, so
// loading derives its internal volume and slope force, and stacking its alignment and offset force.
// While drawing, the lines, the alignment ray of the volume below and the movement vector that gives
// e_g (Fig. 2b) are shown. In the independent-branch mode (Algorithm 2) a click on the trunk first
// picks where the volume attaches; the drawing plane then passes through that point.
#pragma once

#include "grown/grown_scene.h"

#include "engine/render_types.h"
#include "growth/scene/edit_command.h"

#include <glm/vec3.hpp>

#include <optional>
#include <vector>

namespace sylva {

class VolumeTool {
public:
    enum class Mode {
        Stacked,     // V: the new volume is stacked on the top of the tree's stack
        Independent, // B: click the trunk first; the new volume grows its own sub-trunk from there
    };
    bool active() const { return active_; }
    Mode mode() const { return mode_; }
    void setActive(bool active, Mode mode = Mode::Stacked);
    // What the tool waits for, for the status line.
    const char* prompt() const;

    // Feeds the left button and cursor (window pixels, top-left origin) for tree `treeIndex`. Returns
    // the AddVolume command once the top line is released.
    std::optional<scene::Command> update(bool leftDown, float x, float y, float windowWidth, float windowHeight,
                                         const engine::Camera& camera, const GrownScene& grown, size_t treeIndex,
                                         const scene::Tree& documentTree);

    // The overlay: drawn and rubber-band lines, the alignment ray and the movement vector.
    void appendOverlay(const GrownScene& grown, size_t treeIndex, std::vector<engine::LineVertex>& out) const;

    // World end points of the lines drawn for the last volume made (bottom then top), for reports.
    const std::vector<glm::vec3>& lastDrawn() const { return lastDrawn_; }

private:
    std::optional<glm::vec3> onPlane(float x, float y, float w, float h, const engine::Camera& camera) const;

    bool active_ = false;
    Mode mode_ = Mode::Stacked;
    std::optional<glm::vec3> attach_; // Independent: the picked trunk point, tree-local
    int host_ = 0;                    // Independent: the volume whose trunk it is
    bool dragging_ = false;
    glm::vec3 planePoint_{0}, planeNormal_{0, 0, 1}; // world; the normal points toward the viewer
    std::vector<glm::vec3> points_;                  // world end points drawn so far (0, 2 or 4)
    glm::vec3 dragStart_{0}, dragEnd_{0};
    std::vector<glm::vec3> lastDrawn_;
};

} // namespace sylva
