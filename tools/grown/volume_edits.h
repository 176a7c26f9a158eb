// Edits the window makes to one volume, as scene commands: resize, change height, lean, add and delete
// (parameter edits come from the growth-parameter table). Each reads the volume as the document holds it
// (either form) and keeps that form, so a drawn volume stays drawn.
#pragma once

#include "growth/scene/edit_command.h"
#include "growth/scene/scene.h"

#include <optional>

namespace sylva {

// The tree as the document holds it now, made explicit if it is not yet (what the first edit does).
std::optional<scene::Tree> documentTree(const scene::Scene& scene, uint32_t id);

// The volume's centres and diameters, whichever form it is stored in.
scene::Frustum frustumOf(const scene::Volume& volume);

// A SetVolume giving the volume these diameters and this top centre (cb stays), in its own form.
scene::Command reshapeVolume(uint32_t tree, int index, const scene::Volume& volume, double wb, double wt,
                             const scene::Vec3& ct);

// The top of the tree's main stack: the volume a new stacked volume sits on.
int stackTop(const scene::Tree& tree);

// An AddVolume stacked on `top` (the stack's highest volume): as wide at its bottom as `top` is at its
// top, narrowing to 40%, 60% of `top`'s height tall.
scene::Command addStackedVolume(uint32_t tree, const scene::Tree& t, int top);

// An AddVolume growing independently from the trunk of volume `host` at 40% of its height, leaning
// 50 degrees toward +x.
scene::Command addIndependentVolume(uint32_t tree, const scene::Tree& t, int host);

} // namespace sylva
