// The sketch tool (K; docs/sketch-model.md): a sketched tree drawn with the mouse, after the
// sketch-based modeling thesis. A click on the terrain with no sketched tree selected plants a new
// one; then every stroke (press, drag, release) is one of
//   - a cut or an erase: it crosses a branch away from both of its ends, or crosses one twice;
//   - a lasso: a closed stroke around predicted branches picks them;
//   - an outline: the first waits, the second makes a branch of the two.
// A click on a predicted branch picks it; a double click (or G, for pens) grows suggestions there: on
// a predicted branch it picks it, on the trunk it predicts, on the branch the last prediction grew on
// it propagates, on any other branch it predicts. Turning the view away from the one the sketch was
// drawn in spreads the sketch into 3D, once. Every change is a scene::SketchEdit in the window
// camera's pixels (world camera), so undo, save and the command log cover it; the overlay shows the
// branches, the stroke being drawn and the branch it would cut (orange) or erase (red).
#pragma once

#include "view/interaction_tool.h"

#include "growth/scene/edit_command.h"
#include "growth/sketch/cut_stroke.h"

#include <glm/vec2.hpp>

#include <optional>
#include <utility>
#include <vector>

namespace sylva {

class SketchTool final : public InteractionTool {
public:
    const char* name() const override { return "sketch"; }
    const char* prompt() const override;
    bool needsSelection() const override { return false; }
    void reset() override;
    void pointer(const PointerEvent& event, ToolContext& context) override;
    void appendOverlay(const ToolContext& context, const engine::Camera& camera,
                       std::vector<engine::LineVertex>& out) const override;

    // G: what a double click does, at the pointer.
    void suggest(const PointerEvent& event, ToolContext& context);
    // The sketch panel while the tool is active: the tree, its branches and the leaf colour.
    void drawPanel(ToolContext& context);
    // The id of the sketched tree being drawn.
    std::optional<uint32_t> tree() const { return tree_; }

private:
    struct WaitingOutline {
        std::vector<glm::dvec2> points;
        sketch::SketchCamera camera; // world; the second outline must be drawn in the same view
    };

    // The sketched tree being drawn, from the document; adopts a newly selected sketched tree.
    std::optional<scene::Tree> activeTree(ToolContext& context);
    void plant(const PointerEvent& event, ToolContext& context);
    void press(const PointerEvent& event, ToolContext& context);
    void extend(glm::vec2 position);
    void release(const PointerEvent& event, ToolContext& context);
    void finishStroke(ToolContext& context, const scene::Tree& tree);
    void click(ToolContext& context, const scene::Tree& tree);
    void growSuggestions(ToolContext& context, const scene::Tree& tree, int branch);
    void spreadIfTurned(const PointerEvent& event, ToolContext& context, const scene::Tree& tree);
    // The stroke cuts or erases a branch: it crosses one twice, or once away from both its ends.
    bool cuts() const;
    // The stroke is closed and encloses predicted branches.
    bool lassoes() const;
    void apply(ToolContext& context, const scene::Command& command);

    std::optional<uint32_t> tree_;          // the sketched tree, by id
    std::optional<uint32_t> seenSelection_; // the selection (index into grown.trees) last seen
    // The trees this tool has spread, with the first view they were spread from: once per first view,
    // so undoing the spread does not bring it back, and a tree drawn anew (a new trunk) spreads again.
    std::vector<std::pair<uint32_t, sketch::SketchCamera>> spread_;

    bool drawing_ = false;
    uint8_t strokeModifiers_ = kNoModifier; // held when the stroke began: Shift a twig, Alt an envelope
    std::vector<glm::dvec2> stroke_;   // window pixels, from press to now
    sketch::SketchCamera strokeWorld_; // the camera the stroke is drawn in, world and tree-local
    sketch::SketchCamera strokeLocal_;
    sketch::SketchTree strokeTree_;    // the tree as the stroke began (the hit test points into it)
    sketch::StrokeHitTest hits_;
    sketch::StrokeTarget target_;
    std::optional<WaitingOutline> waiting_;

    double lastPress_ = -1e9;    // time of the last press that did not end a double click
    glm::dvec2 lastPressAt_{0};
    bool doublePress_ = false;   // this press is a double click's second
    std::optional<uint32_t> clickPicked_; // the branch the first click of a double click picked
    glm::vec2 viewport_{1280, 720};       // the window size the pointer last saw
    std::optional<glm::dvec3> pendingColor_; // the leaf colour being chosen, applied on release
};

} // namespace sylva
