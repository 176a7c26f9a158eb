// The ecosystem tool (T): shaping the stand on the terrain. One mode at a time, each one command per
// gesture (so undo, save and `sylva replay` cover it):
//   place    a click on the ground adds a tree of the chosen species; a press on a tree selects it
//            and dragging moves it (one placeTree, replaced while the drag goes on);
//   paint, erase, thin, reseed   a drag is one brush stroke of trees (brushStroke);
//   raise, lower, smooth, flatten  a drag is one stroke on the ground (terrainStroke).
// The brush's settings (radius, falloff, density, spacing, species mix, strength) are in the
// ecosystem panel, which drawPanel() draws.
#pragma once

#include "view/interaction_tool.h"

#include "growth/scene/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace sylva {

enum class EcoMode : uint8_t { Place, Paint, Erase, Thin, Reseed, Raise, Lower, Smooth, Flatten };

struct BrushSettings {
    EcoMode mode = EcoMode::Paint;
    double radius = 12;      // metres
    double falloff = 0.5;    // fraction of the radius
    double density = 120;    // trees per hectare (paint)
    double minDistance = 4;  // metres (paint)
    double fraction = 0.5;   // thin
    double strength = 1;     // metres (raise, lower) or blend (smooth, flatten)
    std::vector<scene::SpeciesWeight> mix; // paint; empty: the chosen species alone
    std::string species;     // the species placed, and painted when mix is empty
};

class EcosystemTool final : public InteractionTool {
public:
    const char* name() const override { return "ecosystem"; }
    const char* prompt() const override;
    bool needsSelection() const override { return false; }
    void reset() override;
    void pointer(const PointerEvent& event, ToolContext& context) override;
    void appendOverlay(const ToolContext& context, const engine::Camera& camera,
                       std::vector<engine::LineVertex>& out) const override;

    // The panel's brush and placement section; the selected tree's place, turn, duplicate, delete.
    void drawPanel(ToolContext& context);
    // The terrain section: its size, relief, feature size and seed (setTerrain; a drag is one undo step).
    void drawTerrainPanel(ToolContext& context);
    BrushSettings& settings() { return settings_; }
    int strokes() const { return strokes_; }

private:
    void press(const PointerEvent& event, ToolContext& context);
    void drag(const PointerEvent& event, ToolContext& context);
    void release(ToolContext& context);
    std::string applyStroke(ToolContext& context);
    void selectedTreeButtons(ToolContext& context);

    BrushSettings settings_;
    std::vector<scene::Vec2> path_;        // the stroke being drawn
    std::optional<scene::Vec2> hover_;     // the ground under the pointer
    std::optional<uint32_t> moving_;       // the tree being dragged (its id)
    bool moved_ = false;                   // the drag has a placeTree in the history to replace
    int strokes_ = 0;
};

} // namespace sylva
