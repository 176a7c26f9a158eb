// The window's "wind and sky" section (ecosystem panel): the scene's wind and time of day as sliders
// that apply setWind and setSky commands (one drag, one undo step), so undo, save and replay cover them.
#pragma once

#include "view/edit_panel.h"

namespace sylva {

void drawWeatherPanel(LiveForest& live, EditUiState& ui);

} // namespace sylva
