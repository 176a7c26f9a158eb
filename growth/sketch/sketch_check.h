// The rules every SketchTree keeps (the loader, edit commands and the sketch operations rely on them):
// ids increasing, parents earlier in the list, positions in [0, 1], outlines with paired sample counts
// in range and finite coordinates within the tree-local extent, a camera that can see.
#pragma once

#include "sketch_tree.h"

#include <string>

namespace sketch {

constexpr size_t kMaxBranches = 100000;
constexpr double kMaxCoordinate = 1000; // tree-local metres

struct SketchProblem {
    std::string pointer; // relative to the sketch object, e.g. "/branches/3/left"; empty when fine
    std::string reason;
    bool ok() const { return reason.empty(); }
};

// `before`, when given, is an earlier state of the same tree already checked: outlines it shares
// (the same shape object under the same id) are not checked again, so an edit pays for what it changed.
SketchProblem checkSketch(const SketchTree& tree, const SketchTree* before = nullptr);

// Empty when the camera is usable, else why not (relative pointer and reason).
SketchProblem checkCamera(const SketchCamera& camera);

} // namespace sketch
