// The window's ways of using the pointer. Each tool (select and drag handles, draw a stacked volume,
// draw an independent branch, and the tools to come) implements InteractionTool: the window hands the
// active tool one PointerEvent a frame and asks it for its overlay lines. docs/walkthroughs/
// add_interaction_tool.md walks through adding one.
#pragma once

#include "view/picking.h"

#include "grown/live_forest.h"
#include "view/edit_panel.h"

#include "growth/scene/command_json.h"

#include "engine/render_types.h"

#include <glm/vec2.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace sylva {

// Modifier keys held with a key or a pointer event (bit flags).
enum Modifier : uint8_t {
    kNoModifier = 0,
    kCtrl = 1,
    kShift = 2,
    kAlt = 4,
};

// The pointer as one frame saw it. Positions are window pixels with a top-left origin.
struct PointerEvent {
    glm::vec2 position{0};
    glm::vec2 delta{0};      // motion since the last frame
    glm::vec2 windowSize{1};
    bool leftDown = false;
    bool leftPressed = false;  // went down this frame
    bool leftReleased = false; // went up this frame
    bool rightDown = false;
    uint8_t modifiers = kNoModifier;
    double time = 0; // seconds (glfwGetTime), for double clicks
    engine::Camera camera;
    PickRay ray; // the world-space ray through `position`
};

// What tools did, for the window's report on exit (tests read it).
struct ToolReport {
    int drawnVolumes = 0;               // volumes made by drawing two lines
    std::vector<glm::vec3> lastDrawn;   // world end points of the last drawn volume: bottom, then top line
    int sketchEdits = 0;                // sketch commands the sketch tool applied
};

// Every step the window applied to the document, in order, as a sylva-script (`sylva view
// --command-log`): `sylva replay SCENE LOG` then gives the document the window holds. A replaced
// command (replaceLast: one drag, one undo step) is logged as an undo and the new command, as the
// history did it. Edits that go to the LiveForest directly are not logged; complete() tells, by
// replaying the log on a copy of the starting document as it goes. Implemented in view_app.cpp.
// The window's --command-log: every step LiveForest reports (LiveForest::setListener), as a script.
class CommandLog {
public:
    void record(scene::ScriptStep step)
    {
        step.pointer = "/commands/" + std::to_string(script_.steps.size());
        script_.steps.push_back(std::move(step));
    }
    const scene::Script& script() const { return script_; }

private:
    scene::Script script_;
};

// What a tool may read and change: the grown scene, the live document (every change is a command
// through it), the edit panel's state (selected volume, status line) and the tree selection.
struct ToolContext {
    const GrownScene& grown;
    LiveForest& live;
    EditUiState& ui;
    std::optional<uint32_t>& selected; // index into grown.trees
    ToolReport& report;
    bool overlaysVisible = true;
};


class InteractionTool {
public:
    virtual ~InteractionTool() = default;
    // A short name for the tool bar and the help overlay.
    virtual const char* name() const = 0;
    // What the tool waits for, shown while it is active; empty for none.
    virtual const char* prompt() const { return ""; }
    // Whether the tool works on the selected tree (it is left when nothing is selected).
    virtual bool needsSelection() const { return true; }
    // Called when the tool becomes active or is left: forget any gesture in progress.
    virtual void reset() {}
    // One frame's pointer state, when the pointer is over the scene (not over a panel).
    virtual void pointer(const PointerEvent& event, ToolContext& context) = 0;
    // World-space lines the tool shows (drawn lines, handles, guides).
    virtual void appendOverlay(const ToolContext& context, const engine::Camera& camera,
                               std::vector<engine::LineVertex>& out) const = 0;
};

// A line colour packed as the renderer's RGBA8.
uint32_t lineColor(float r, float g, float b, float a = 1.0f);

// A small three-axis cross at a world point.
void appendCross(glm::vec3 at, float size, uint32_t color, std::vector<engine::LineVertex>& out);

} // namespace sylva
