// The sketch operations (docs/sketch-model.md), each changing a SketchTree in place or, on an error,
// leaving it as it was. Cameras are tree-local (treeLocalCamera() in sketch_camera.h); strokes are
// pixel coordinates of that camera. These are what the scene's edit commands run (edit_command.h).
#pragma once

#include "sketch_tree.h"

#include <glm/vec2.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sketch {

using Stroke = std::vector<glm::dvec2>;

struct EditResult {
    bool ok = true;
    std::string field; // the argument the error is about ("left", "branch", ...), may be empty
    std::string error;
};

// A branch from its two outline strokes: the trunk on an empty tree (moved so its base is the tree's
// base), else a child of the nearest branch, its base snapped onto that branch's axis and its outlines
// in the plane through the attach point parallel to the screen.
EditResult sketchBranch(SketchTree& tree, const SketchCamera& camera, const Stroke& left, const Stroke& right);

// A fine branch from one stroke (its axis): a child of the nearest branch as for sketchBranch, its radius
// tapering from half the parent's radius there to 15% of that at the tip.
EditResult sketchTwig(SketchTree& tree, const SketchCamera& camera, const Stroke& points);

// Stretches the trunk's children (each with its subtree, lengths only: radii stay) so their tips,
// seen from `camera`, touch the closed polygon drawn around the tree; children whose base lies outside
// it stay.
EditResult fitEnvelope(SketchTree& tree, const SketchCamera& camera, const Stroke& polygon);

// Spreads the branches drawn before the first spread around their parents in 3D (spread.cpp), keeping
// the sketch as `camera` (default: the first view) sees it. Recomputed from the drawn outlines, so
// spreading twice gives the same tree.
EditResult spreadTree(SketchTree& tree, const std::optional<SketchCamera>& camera);

// Cuts (one crossing) or erases (two or more) the branch the stroke crosses (cut_stroke.h).
EditResult applyStroke(SketchTree& tree, const SketchCamera& camera, const Stroke& points);

// Predicted children on `branch` (predict.cpp); on the trunk, predicting again while the last
// prediction there is fresh moves on to the next crown shape. `seed` is the tree's seed.
EditResult predict(SketchTree& tree, uint32_t branch, uint64_t seed);

// Predicted branches become ordinary (picked) branches: by id, or those a lasso encloses.
EditResult pick(SketchTree& tree, const std::vector<uint32_t>& ids);
EditResult pickLasso(SketchTree& tree, const SketchCamera& camera, const Stroke& polygon);

// Copies `branch`'s children (relative positions, angles and lengths, scaled) onto its siblings.
EditResult propagate(SketchTree& tree, uint32_t branch);

} // namespace sketch
