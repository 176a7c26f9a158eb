// The species panel (in the ecosystem window, T): the scene's species with their tree counts; the
// chosen one's volume templates (random ranges per stack level), stack count, variants, growth
// parameters and bark as sliders. Every change is one setSpecies command (a drag replaces its own
// command, so one drag is one undo step); LiveForest regrows every tree of the species from its own
// seed, nearest first. Also: add from a preset, duplicate, rename, delete, save as a preset file, and
// derive a species from the selected tree.
#pragma once

#include "view/edit_panel.h"

#include "grown/live_forest.h"

#include <optional>
#include <string>

namespace sylva {

struct SpeciesUiState {
    std::string chosen;        // the species being edited (also what the ecosystem tool places)
    int level = 0;             // its template shown
    char rename[65] = {};
    char derived[65] = "derived";
    char presetPath[256] = "species.json";
};

// `selectedTree` is the window's selection (an id), for "derive from the selected tree".
void drawSpeciesPanel(LiveForest& live, const GrownScene& grown, std::optional<uint32_t> selectedTree,
                      SpeciesUiState& species, EditUiState& ui);

} // namespace sylva
