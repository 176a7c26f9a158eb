// Private to sylva_scene: the understory commands' apply logic (edit_command.h: SetUnderstoryLayer,
// DeleteUnderstoryLayer, UnderstoryStroke), called by applyCommand().
#pragma once

#include "edit_command.h"
#include "terrain_commands.h" // CommandFailure

#include <optional>

namespace scene::detail {

// Each changes `scene` and adds the Restore step that puts the understory back to `revert`, or leaves
// `scene` and `revert` unchanged and says why not.
std::optional<CommandFailure> setUnderstoryLayer(Scene& scene, const SetUnderstoryLayer& command, Revert& revert);
std::optional<CommandFailure> deleteUnderstoryLayer(Scene& scene, const DeleteUnderstoryLayer& command, Revert& revert);
std::optional<CommandFailure> understoryStroke(Scene& scene, const UnderstoryStroke& command, Revert& revert);

} // namespace scene::detail
