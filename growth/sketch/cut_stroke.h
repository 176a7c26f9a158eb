// Cut and erase (thesis Sec. 3.3, 4.4; docs/sketch-model.md, "Cut and erase"): which branch a single
// stroke crosses and how often, kept up to date point by point while the stroke is drawn (the window's
// preview), and the edit it makes on release (applyStroke() in sketch_edit.h).
#pragma once

#include "sketch_camera.h"
#include "sketch_edit.h"

#include <glm/vec2.hpp>

#include <optional>
#include <vector>

namespace sketch {

struct StrokeTarget {
    int branch = -1;    // index into SketchTree::branches, -1 when the stroke crosses none
    uint32_t id = 0;
    int crossings = 0;  // 1: a cut, 2 or more: an erase
    double cutAt = 0;   // normalized arc length on the branch of the first crossing
    bool erase() const { return crossings >= 2; }
};

// The projected axes of every branch, tested against each new segment of a stroke: a stroke of S
// segments over a tree of B branches costs S bounding-box tests per branch (boxes bounding each
// branch's sphere on screen), and a branch's axis is projected and tested only where the boxes meet.
class StrokeHitTest {
public:
    void begin(const SketchTree& tree, const SketchCamera& camera);
    void add(glm::dvec2 point);
    // The branch crossed most often; ties go to the one nearer the trunk, then the lower id.
    StrokeTarget target() const;

private:
    struct Projected {
        std::vector<glm::dvec2> axis; // projected when a stroke segment first nears the branch
        glm::dvec2 lo, hi;            // on screen: the exact box once projected, else a bound
        bool projected = false;
        int crossings = 0;
        size_t firstSegment = 0;
        double firstU = 0;
    };
    void project(size_t branch);

    const SketchTree* tree_ = nullptr;
    std::optional<CameraModel> camera_;
    std::vector<Projected> branches_;
    std::vector<int> depth_;
    std::vector<glm::dvec2> stroke_;
};

} // namespace sketch
