// Private to sylva_scene: the terrain commands' apply logic (edit_command.h, SetTerrain and
// TerrainStroke), called by applyCommand().
#pragma once

#include "edit_command.h"

#include <optional>
#include <string>

namespace scene::detail {

struct CommandFailure {
    std::string field;  // the command's key at fault ("/size", "/edit/radius"), or "" for the whole command
    std::string reason;
};

// Each changes `scene` and adds the Restore step that puts the old terrain back to `revert`, or leaves
// `scene` and `revert` unchanged and says why not.
std::optional<CommandFailure> setTerrain(Scene& scene, const SetTerrain& command, Revert& revert);
std::optional<CommandFailure> terrainStroke(Scene& scene, const TerrainStroke& command, Revert& revert);

} // namespace scene::detail
