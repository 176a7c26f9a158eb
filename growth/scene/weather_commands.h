// Private to sylva_scene: the wind and sky commands' apply logic (edit_command.h: SetWind, SetSky),
// called by applyCommand().
#pragma once

#include "edit_command.h"
#include "terrain_commands.h" // CommandFailure

#include <optional>

namespace scene::detail {

// Each changes `scene` and adds the Restore step that puts the old value back to `revert`, or leaves
// `scene` and `revert` unchanged and says why not.
std::optional<CommandFailure> setWind(Scene& scene, const SetWind& command, Revert& revert);
std::optional<CommandFailure> setSky(Scene& scene, const SetSky& command, Revert& revert);

} // namespace scene::detail
