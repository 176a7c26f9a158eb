// A sketched tree (docs/sketch-model.md): branches made from pairs of drawn outline strokes, after the
// sketch-based modeling thesis (two-stroke branches, 3D spread, cut and erase, prediction, picking,
// propagation). Plain values in tree-local metres (the tree's base is the origin, Y up), doubles as
// stored in the scene file.
//
// A branch's geometry is its two outlines, resampled by arc length into the same number of samples:
// the midpoints of paired samples are its medial axis and half their distance its radius. Geometry is
// held through a shared pointer to immutable data, so copying a SketchTree (for undo) copies pointers,
// and an edit replaces only the shapes it changes (the mesh cache keys on that pointer).
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sketch {

constexpr uint32_t kNoParent = UINT32_MAX;
constexpr int kMinSamples = 2;
constexpr int kMaxSamples = 256;

enum class BranchKind : uint8_t { Sketched, Predicted, Picked };

// Two outlines with equal sample counts in [kMinSamples, kMaxSamples], sample 0 at the base.
struct Outline {
    std::vector<glm::dvec3> left, right;
    bool operator==(const Outline&) const = default;
};

struct BranchShape {
    Outline outline;              // the branch as it is now
    std::optional<Outline> drawn; // a branch drawn before the tree was spread: its outlines as drawn,
                                  // flat in the drawing plane (spread recomputes `outline` from these)
    bool operator==(const BranchShape&) const = default;
};

struct SketchBranch {
    uint32_t id = 0;                    // unique in the tree; branches are stored in increasing id order
    uint32_t parent = kNoParent;        // the parent's id; kNoParent only for the trunk (the first branch)
    double position = 0;                // normalized arc length on the parent's axis, [0, 1]
    BranchKind kind = BranchKind::Sketched;
    std::shared_ptr<const BranchShape> shape; // never null

    bool operator==(const SketchBranch& o) const
    {
        return id == o.id && parent == o.parent && position == o.position && kind == o.kind &&
               (shape == o.shape || *shape == *o.shape);
    }
};

// A pinhole camera in tree-local metres. Pixels: x right, y down, (0, 0) the top-left corner of the
// image, (width, height) its bottom-right; up is +Y.
struct SketchCamera {
    glm::dvec3 position{0, 1.7, -10};
    glm::dvec3 target{0, 1.7, 0}; // != position, not straight above or below it
    double fovY = 50;             // vertical field of view, degrees, (1, 179)
    int width = 1280;             // pixels, [16, 16384]
    int height = 720;
    bool operator==(const SketchCamera&) const = default;
};

enum class SpreadRule : uint8_t { Bounded, Thesis };

// The eight Weber-Penn crown shapes in the thesis's order (shape_ratio.h).
enum class CrownShape : uint8_t {
    Conical, Spherical, Hemispherical, Cylindrical, TaperedCylindrical, Flame, InverseConical, TendFlame
};
constexpr int kCrownShapeCount = 8;

// The last prediction: which branch it grew on and with which shape. `fresh` until a branch of it is
// picked: double-clicking the trunk again while fresh moves on to the next shape.
struct Prediction {
    uint32_t branch = kNoParent;
    CrownShape shape = CrownShape::Conical;
    bool fresh = false;
    bool operator==(const Prediction&) const = default;
};

// A drawn leaf shape (docs/sketch-model.md, "Leaf shape"): the blade's half-width at kBladeStations
// stations from the stalk to the tip, station i at (i + 0.5) / kBladeStations of the blade, in units of
// the card's size (the blade spans the card from 0.12 to 0.97 of its height, as the procedural one).
constexpr int kBladeStations = 16;
constexpr double kBladeMaxHalfWidth = 0.37; // the renderer's card is trimmed to |x| <= 0.38

struct SketchLeaves {
    glm::dvec3 color{0.23, 0.45, 0.12}; // linear RGB, each [0, 1]
    double size = 0.25;                 // metres, (0, 5]
    int perBranch = 20;                 // [0, 256]
    std::vector<double> blade;          // empty: the procedural blade; else kBladeStations half-widths,
                                        // each [0, kBladeMaxHalfWidth], not all 0
    bool operator==(const SketchLeaves&) const = default;
};

struct SketchTree {
    std::optional<SketchCamera> view;   // the first view: the camera the trunk was drawn in
    SpreadRule spreadRule = SpreadRule::Bounded;
    bool spread = false;                // the first sketch has been spread into 3D
    uint32_t nextId = 0;                // the id the next new branch gets
    uint32_t predictions = 0;           // predictions made so far: seeds the next one
    Prediction prediction;
    std::optional<SketchLeaves> leaves; // leaves on every terminal branch once set
    std::vector<SketchBranch> branches; // increasing ids, so every parent precedes its children
    bool operator==(const SketchTree&) const = default;
};

// Index of branch `id` in tree.branches, or -1.
int findBranch(const SketchTree& tree, uint32_t id);

// Every branch's index by id (-1 for ids not in the tree), for loops that look up many parents.
std::vector<int> indexById(const SketchTree& tree);

// For each branch index, the indices of its children (in id order).
std::vector<std::vector<int>> childrenOf(const SketchTree& tree);

// Removes the branches whose indices are marked and every branch below them; keeps the order.
void removeSubtrees(SketchTree& tree, std::vector<char> marked);

// Kind names in files and in `sylva inspect`: "sketched", "predicted", "picked".
const char* kindName(BranchKind kind);
std::optional<BranchKind> kindFromName(const std::string& name);

// A branch with a fresh shape, for edits: copies `b` and gives it `shape`.
inline SketchBranch withShape(const SketchBranch& b, BranchShape shape)
{
    SketchBranch out = b;
    out.shape = std::make_shared<const BranchShape>(std::move(shape));
    return out;
}

} // namespace sketch
