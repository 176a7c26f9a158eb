// Stacked growth volumes from a tree's silhouette, for `sylva fit` (beyond Kim 2013: the paper's user
// traces volumes over a photo by hand, Fig. 8; this proposes them).
//
// Per mask row the tree's left and right extent; the bare trunk at the bottom is found where the width
// jumps (the crown start); the crown rows are split into N contiguous runs by dynamic programming over
// row breakpoints, each run's width fitted as a straight line (least squares): a frustum seen from the
// side. N is given, or chosen in [1, maxAuto] by the least relative error plus a penalty per volume.
// The lowest volume starts at the trunk base and carries the crown start; each next volume is stacked
// on the one below it. The image is taken as an orthographic side view, rows to metres by the tree's
// height. Deterministic and thread-safe (pure functions).
#pragma once

#include "fit/silhouette.h"

#include "growth/scene/scene.h"

#include <array>
#include <string>
#include <vector>

namespace sylva {

struct FitOptions {
    int volumes = 0;          // 0: choose 1..maxAuto; else exactly this many, [1, 16]
    int maxAuto = 3;
    double heightMetres = 10; // the tree's height (trunk base to the top of the crown), metres
    // Automatic count: score = relative RMS width error + penalty * (N - 1).
    double penaltyPerVolume = 0.006;
    // Shortest run as a fraction of the crown's rows (a volume cannot be a sliver).
    double minRunFraction = 0.08;
};

struct FittedVolume {
    std::array<double, 3> cb = {0, 0, 0}; // bottom centre, tree-local metres (x right, y up, z 0)
    std::array<double, 3> ct = {0, 1, 0}; // top centre
    double wb = 0;                        // bottom diameter, metres
    double wt = 0;                        // top diameter, metres
    int rowTop = 0;                       // the image rows it was fitted to (inclusive)
    int rowBottom = 0;
};

struct FitResult {
    bool ok = false;
    std::string error;                // when !ok, e.g. "no tree found in the image"
    std::vector<FittedVolume> volumes; // volume 0 from the trunk base, each next one stacked on it
    double crownStart = 0;            // fraction of volume 0's height below which the trunk is bare
    double metresPerPixel = 0;
    int rowTop = 0, rowBottom = 0;    // the tree's first and last mask rows
    double baseX = 0;                 // the trunk base's column (pixel centre units)
    int crownRow = 0;                 // the lowest crown row
    double rmsError = 0;              // RMS of the fitted widths against the row widths, metres
    double relativeError = 0;         // rmsError / the widest row
    std::vector<double> errorByCount; // relative error for N = 1, 2, ... as tried
};

FitResult fitVolumes(const Mask& mask, const FitOptions& options = {});

// A `sylva-scene` Document holding the fit: one explicit tree (id 0 at the origin) with the volumes in
// the generated form (cb/ct/wb/wt), stacked on their parents, volume 0 with the crown start, a flat
// terrain and a camera that frames the tree from the front (+z, looking along -z). Requires fit.ok.
scene::Scene fittedScene(const FitResult& fit);

} // namespace sylva
