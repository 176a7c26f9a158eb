// Private to sylva_scene: the look commands' apply logic (edit_command.h, SetSeason), called by
// applyCommand().
#pragma once

#include "edit_command.h"
#include "terrain_commands.h" // CommandFailure

#include <optional>

namespace scene::detail {

// Sets (or, unset, removes) the scene's season and adds the Restore step that puts the old one back, or
// leaves `scene` and `revert` unchanged and says why not. No tree changes: looks are render-side.
std::optional<CommandFailure> setSeason(Scene& scene, const SetSeason& command, Revert& revert);

} // namespace scene::detail
