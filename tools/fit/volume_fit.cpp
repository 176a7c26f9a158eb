// Stacked frusta fitted to a silhouette's row widths: a piecewise-linear least-squares fit with its
// breakpoints chosen by dynamic programming (segmented regression, as in Bellman 1961, "On the
// approximation of curves by line segments using dynamic programming").
#include "fit/volume_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sylva {

namespace {

// One bin of crown rows, bottom to top: its weight (rows), mean height, width and centre, in metres.
struct Bin {
    double w = 0, y = 0, width = 0, centre = 0;
    int rowTop = 0, rowBottom = 0;
};

// Prefix sums for weighted least-squares lines v = a + b * y over bins [i, j).
struct LineSums {
    std::vector<double> sw, sy, syy, sv, svy, svv;

    explicit LineSums(const std::vector<Bin>& bins, bool centre)
    {
        const size_t n = bins.size();
        for (std::vector<double>* v : {&sw, &sy, &syy, &sv, &svy, &svv})
            v->assign(n + 1, 0.0);
        for (size_t i = 0; i < n; ++i) {
            const double w = bins[i].w, y = bins[i].y, v = centre ? bins[i].centre : bins[i].width;
            sw[i + 1] = sw[i] + w;
            sy[i + 1] = sy[i] + w * y;
            syy[i + 1] = syy[i] + w * y * y;
            sv[i + 1] = sv[i] + w * v;
            svy[i + 1] = svy[i] + w * v * y;
            svv[i + 1] = svv[i] + w * v * v;
        }
    }

    // The line's intercept and slope; a constant when the bins share one height.
    std::pair<double, double> line(size_t i, size_t j) const
    {
        const double w = sw[j] - sw[i], y = sy[j] - sy[i], yy = syy[j] - syy[i];
        const double v = sv[j] - sv[i], vy = svy[j] - svy[i];
        const double vary = yy - y * y / w;
        const double b = vary > 1e-12 ? (vy - y * v / w) / vary : 0.0;
        return {(v - b * y) / w, b};
    }

    // Weighted sum of squared residuals of that line.
    double sse(size_t i, size_t j) const
    {
        const double w = sw[j] - sw[i], y = sy[j] - sy[i], yy = syy[j] - syy[i];
        const double v = sv[j] - sv[i], vy = svy[j] - svy[i], vv = svv[j] - svv[i];
        const double vary = yy - y * y / w, cov = vy - y * v / w;
        const double e = vv - v * v / w - (vary > 1e-12 ? cov * cov / vary : 0.0);
        return std::max(0.0, e);
    }
};

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double round3(double v) { return std::round(v * 1000.0) / 1000.0; }

// Metres written to the scene: to the millimetre, or finer where a volume is under 10 cm high, so that
// every volume keeps at least 100 steps of its height (to the millimetre, a 5 cm tree's volumes
// collapsed to cb == ct and the fitted scene did not load).
struct MetreRounding {
    double scale = 1000.0;

    explicit MetreRounding(const std::vector<FittedVolume>& volumes)
    {
        double shortest = std::numeric_limits<double>::infinity();
        for (const FittedVolume& v : volumes)
            shortest = std::min(shortest, v.ct[1] - v.cb[1]);
        if (shortest < 0.1)
            scale = std::pow(10.0, 2 - std::floor(std::log10(shortest)));
    }
    double operator()(double v) const { return std::round(v * scale) / scale; }
};

} // namespace

FitResult fitVolumes(const Mask& mask, const FitOptions& options)
{
    FitResult out;
    const int w = mask.width, h = mask.height;
    std::vector<int> left(size_t(std::max(h, 0)), -1), right(size_t(std::max(h, 0)), -1);
    int top = -1, bottom = -1;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (mask.on[size_t(y) * size_t(w) + size_t(x)]) {
                if (left[size_t(y)] < 0)
                    left[size_t(y)] = x;
                right[size_t(y)] = x;
                if (top < 0)
                    top = y;
                bottom = y;
            }
    const int rows = bottom - top + 1;
    if (top < 0 || rows < 16 || mask.area() < 64) {
        out.error = "no tree found in the image (the silhouette is empty or under 16 rows high)";
        return out;
    }
    for (int y = top + 1; y <= bottom; ++y)
        if (left[size_t(y)] < 0) {
            left[size_t(y)] = left[size_t(y - 1)];
            right[size_t(y)] = right[size_t(y - 1)];
        }
    auto widthPx = [&](int y) { return double(right[size_t(y)] - left[size_t(y)] + 1); };
    auto centrePx = [&](int y) { return 0.5 * double(left[size_t(y)] + right[size_t(y)]); };

    const double s = options.heightMetres / rows;
    out.metresPerPixel = s;
    out.rowTop = top;
    out.rowBottom = bottom;
    double maxWidth = 0;
    for (int y = top; y <= bottom; ++y)
        maxWidth = std::max(maxWidth, widthPx(y));

    // The bare trunk: the bottom rows' width; the crown starts where the width jumps well above it.
    const int baseRows = std::max(2, int(std::lround(0.02 * rows)));
    std::vector<double> baseWidths;
    double baseX = 0;
    for (int y = bottom; y > bottom - baseRows; --y) {
        baseWidths.push_back(widthPx(y));
        baseX += centrePx(y) / baseRows;
    }
    out.baseX = baseX;
    const double trunkWidth = median(baseWidths);
    int crownRow = bottom;
    if (trunkWidth < 0.2 * maxWidth) {
        const double jump = std::max(2.5 * trunkWidth, 0.12 * maxWidth);
        for (int y = bottom; y >= top + 2; --y)
            if (widthPx(y) > jump && widthPx(y - 1) > jump && widthPx(y - 2) > jump) {
                crownRow = y;
                break;
            }
    }
    out.crownRow = crownRow;

    // Crown rows, bottom to top, in at most 512 bins.
    const int crownRows = crownRow - top + 1;
    const int binCount = std::min(crownRows, 512);
    std::vector<Bin> bins(static_cast<size_t>(binCount));
    for (int b = 0; b < binCount; ++b) {
        Bin& bin = bins[size_t(b)];
        const int j0 = int(int64_t(b) * crownRows / binCount), j1 = int(int64_t(b + 1) * crownRows / binCount);
        bin.rowBottom = crownRow - j0;
        bin.rowTop = crownRow - (j1 - 1);
        for (int j = j0; j < j1; ++j) {
            const int y = crownRow - j;
            bin.w += 1;
            bin.y += (bottom - y + 0.5) * s;
            bin.width += widthPx(y) * s;
            bin.centre += (centrePx(y) - baseX) * s;
        }
        bin.y /= bin.w;
        bin.width /= bin.w;
        bin.centre /= bin.w;
    }
    const LineSums widths(bins, false), centres(bins, true);

    const int minRun = std::max(2, int(std::ceil(options.minRunFraction * binCount)));
    const int maxCount = options.volumes > 0 ? options.volumes : std::max(1, options.maxAuto);
    const int feasible = std::min(maxCount, binCount / minRun);
    if (feasible < (options.volumes > 0 ? options.volumes : 1)) {
        out.error = "the crown is " + std::to_string(crownRows) + " rows high: too few for " +
                    std::to_string(maxCount) + " volumes";
        return out;
    }

    // cost[n][j]: the least SSE of the first j bins in n runs; from[n][j] the start of the last run.
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const size_t nb = size_t(binCount);
    std::vector<std::vector<double>> cost(size_t(feasible) + 1, std::vector<double>(nb + 1, kInf));
    std::vector<std::vector<size_t>> from(size_t(feasible) + 1, std::vector<size_t>(nb + 1, 0));
    cost[0][0] = 0;
    for (int n = 1; n <= feasible; ++n)
        for (size_t j = size_t(n * minRun); j <= nb; ++j)
            for (size_t i = size_t((n - 1) * minRun); i + size_t(minRun) <= j; ++i) {
                if (cost[size_t(n - 1)][i] == kInf)
                    continue;
                const double c = cost[size_t(n - 1)][i] + widths.sse(i, j);
                if (c < cost[size_t(n)][j]) {
                    cost[size_t(n)][j] = c;
                    from[size_t(n)][j] = i;
                }
            }
    const double totalWeight = widths.sw[nb], maxWidthM = maxWidth * s;
    int chosen = options.volumes;
    double bestScore = kInf;
    for (int n = 1; n <= feasible; ++n) {
        const double rel = std::sqrt(cost[size_t(n)][nb] / totalWeight) / maxWidthM;
        out.errorByCount.push_back(rel);
        const double score = rel + options.penaltyPerVolume * (n - 1);
        if (options.volumes == 0 && score < bestScore) {
            bestScore = score;
            chosen = n;
        }
    }
    out.rmsError = std::sqrt(cost[size_t(chosen)][nb] / totalWeight);
    out.relativeError = out.rmsError / maxWidthM;

    std::vector<std::pair<size_t, size_t>> runs; // bottom to top
    for (size_t n = size_t(chosen), j = nb; n > 0; --n) {
        const size_t i = from[n][j];
        runs.insert(runs.begin(), {i, j});
        j = i;
    }
    for (size_t k = 0; k < runs.size(); ++k) {
        const auto [i, j] = runs[k];
        const int rowTop = bins[j - 1].rowTop, rowBottom = bins[i].rowBottom;
        const double yTop = (bottom - rowTop + 1) * s;
        const double yBottom = k == 0 ? 0.0 : out.volumes.back().ct[1];
        const auto [a, b] = widths.line(i, j);
        const auto [c, d] = centres.line(i, j);
        FittedVolume v;
        v.cb = k == 0 ? std::array<double, 3>{0, 0, 0} : out.volumes.back().ct;
        v.ct = {c + d * yTop, yTop, 0};
        v.wb = std::clamp(a + b * yBottom, 0.0, 200.0);
        v.wt = std::clamp(a + b * yTop, 0.0, 200.0);
        v.rowTop = rowTop;
        v.rowBottom = k == 0 ? bottom : rowBottom;
        out.volumes.push_back(v);
    }
    const double crownBottom = (bottom - crownRow) * s;
    out.crownStart = std::clamp(crownBottom / out.volumes[0].ct[1], 0.0, 0.95);
    out.ok = true;
    return out;
}

scene::Scene fittedScene(const FitResult& fit)
{
    scene::Scene doc;
    const double height = fit.volumes.back().ct[1];
    const MetreRounding metres(fit.volumes);
    double widest = 0;
    for (const FittedVolume& v : fit.volumes)
        widest = std::max({widest, v.wb, v.wt});
    // Frame the taller of the height and the width (as a 16:9 view sees it) with a 30% margin.
    const double frame = 1.3 * std::max(height, widest * 9.0 / 16.0);
    const double fovY = 45;
    const double distance = 0.5 * frame / std::tan(0.5 * fovY * 3.14159265358979 / 180.0);
    doc.terrain.size = {std::max(40.0, std::ceil(4 * widest)), std::max(40.0, std::ceil(2 * distance + 10))};
    doc.cameras.push_back({.name = "front",
                           .position = {0, metres(0.5 * height), metres(distance)},
                           .target = {0, metres(0.5 * height), 0},
                           .fovY = fovY});
    scene::Tree tree;
    tree.id = 0;
    for (size_t k = 0; k < fit.volumes.size(); ++k) {
        const FittedVolume& f = fit.volumes[k];
        scene::Volume v;
        v.name = "fitted " + std::to_string(k + 1);
        v.parent = int(k) - 1;
        v.shape = scene::Frustum{.cb = {metres(f.cb[0]), metres(f.cb[1]), metres(f.cb[2])},
                                 .ct = {metres(f.ct[0]), metres(f.ct[1]), metres(f.ct[2])},
                                 .wb = metres(f.wb),
                                 .wt = metres(f.wt)};
        if (k == 0)
            v.params.crownStart = round3(fit.crownStart);
        tree.volumes.push_back(std::move(v));
    }
    doc.trees.push_back(std::move(tree));
    return doc;
}

} // namespace sylva
