// The window's editing panel: the selected tree's volumes, sliders that turn into scene commands,
// add/delete volume, undo/redo and save (every edit is a command: docs/architecture.md).
#pragma once

#include "grown/live_forest.h"

#include "growth/scene/growth_param_table.h"

#include <string>

namespace sylva {

struct EditUiState {
    int volume = 0;            // the selected volume of the selected tree
    unsigned activeWidget = 0; // ImGui id of the widget being dragged: its edits replace each other
    std::string status;        // the last message (an error, "saved ...")
    int toolRequest = 0;       // set by the panels' tool buttons: 1 draw a stacked volume, 2 an independent one,
                               // 3 the sketch tool (the scene panel)
    bool saveRequest = false;  // set by the panel's save button: the window saves as Ctrl+S does
};

// Applies `command`; a change from the widget group already being dragged replaces the previous one
// (one drag, one undo step). Errors go to ui.status.
void applyFromWidget(LiveForest& live, const scene::Command& command, EditUiState& ui, const char* group);

// One row of the growth-parameter table as a slider over its typical range; true when it changed g.
// `ranges`: tropisms as [min, max] ranges (a species template), else one fixed value (a volume).
bool paramSlider(const scene::GrowthParam& row, const char* label, scene::GrowthParams& g, bool ranges = false);

// Draws the panel for tree `treeIndex` (into grown.trees) and applies what the user changes.
void drawEditPanel(LiveForest& live, const GrownScene& grown, size_t treeIndex, EditUiState& ui);

// Keyboard edits of the selected volume: [ and ] narrow and widen its top by 10%, , and . its bottom,
// Tab selects the next volume. Returns true when something was applied.
bool applyKeyEdit(LiveForest& live, const GrownScene& grown, size_t treeIndex, int key, EditUiState& ui);

} // namespace sylva
