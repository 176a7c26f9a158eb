// Private to sylva_scene: the brush and placement commands' apply logic (brush_commands.cpp), called
// from applyCommand(), and the exclusion of a painted tree that editing or deleting it needs.
#pragma once

#include "edit_command.h"
#include "placed_trees.h"

namespace scene::detail {

bool applyBrushStroke(Scene& scene, const BrushStroke& command, const ApplyOptions& options, ApplyResult& result);
bool applyPlaceTree(Scene& scene, const PlaceTree& command, const ApplyOptions& options, ApplyResult& result);

// Lists `id` in paint stroke `stroke`'s exclude list, with the Revert step that puts the list back.
void excludeFromStroke(Scene& scene, size_t stroke, uint32_t id, Revert& revert);

} // namespace scene::detail
