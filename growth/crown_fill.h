// Crown fill (docs/growth_model.md, "Crown fill"): how well a grown tree fills the growth volumes it
// was asked for, measured on orthographic silhouettes of what the renderer draws (bark triangles and
// leaf blades) from several azimuths.
//
// Per view and volume: fill, the share of the volume's outline (its projected frustum, above the bare
// trunk for a volume that starts a trunk) covered by the silhouette; the covered share of each slice
// of about 0.5 m along the volume's axis (the least is reported). Per view: spill, the share of the
// silhouette outside every volume's whole outline. Gaps are 1 - fill.
#pragma once

#include "bark_mesher.h"
#include "leaves.h"
#include "volume.h"

#include <span>
#include <vector>

namespace growth {

struct TreeResult;
struct TreeSpec;

// What is measured, tree-local.
struct FillGeometry {
    std::vector<glm::vec3> barkPositions; // tree-local, decoded
    std::vector<uint32_t> barkIndices; // triangle list (a grown tree's implied one, written out)
    std::vector<Leaf> leaves;              // decoded
    std::span<const float> leafBlade; // empty: the procedural blade; else 16 half-widths (TreeResult::leafBlade)
    std::span<const Volume> volumes;  // as grown (independent volumes snapped: TreeGrower::spec())
};

struct FillOptions {
    float pixel = 0.1f;                              // metres per pixel
    float slice = 0.5f;                              // slice height along a volume's axis, metres
    std::vector<float> azimuths = {0, 45, 90, 135};  // view azimuths, degrees
    int maxPixels = 4096;                            // per side: a larger tree gets coarser pixels
};

struct VolumeFill {
    double fill = 0;       // covered share of the outline above the bare trunk
    double minSlice = 0;   // least covered share of a slice (1 when the outline is empty)
    int minSliceIndex = 0; // that slice, counted from the bottom of the measured outline
    int slices = 0;
};

struct ViewFill {
    float azimuth = 0;   // degrees
    double spill = 0;    // share of the silhouette outside every volume's outline
    size_t silhouettePixels = 0;
    std::vector<VolumeFill> volumes;
};

struct CrownFill {
    float pixel = 0;                 // metres per pixel used
    std::vector<ViewFill> views;
    std::vector<VolumeFill> mean;    // per volume: fill averaged over the views, minSlice the least of any view
    double spill = 0;                // averaged over the views
};

CrownFill measureCrownFill(const FillGeometry& geometry, const FillOptions& options = {});

// The geometry of a built tree: its bark, leaves and the volumes as its grower used them.
FillGeometry fillGeometryOf(const TreeResult& result, const TreeSpec& grownSpec);

// The frustum part of a volume that is measured: above crownStart for the first volume of a trunk
// (the root and independent volumes), where the trunk is bare, and the whole volume otherwise.
Volume measuredPart(const Volume& v);

} // namespace growth
