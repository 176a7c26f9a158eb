// sylva fit: proposes stacked growth volumes from a tree's silhouette in a photo (silhouette.h,
// volume_fit.h) and writes them as a scene the user then edits (beyond Kim 2013, where the user traces
// volumes over a photo, Fig. 8).
#include "cli/cli_args.h"
#include "cli/command_table.h"
#include "fit/silhouette.h"
#include "fit/volume_fit.h"

#include "growth/scene/scene_load.h"
#include "growth/scene/scene_save.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace sylva {

namespace {

const char* kFitUsage = R"(usage: sylva fit PHOTO [-o SCENE.json] [--volumes N] [--height METRES] [--json]

Proposes stacked growth volumes from the silhouette of a tree in PHOTO (PNG, JPEG, ...), seen from the
side with its trunk base in the picture: the alpha channel when it has one (not all opaque), else the
tree segmented from a plain sky/ground background. The bare trunk is found where the silhouette's width
jumps; the crown's rows are split into stacked frusta fitted to its width (least squares). Prints the
volumes in tree-local metres (x right, y up).
  -o SCENE.json     write a sylva-scene with the tree (volumes in cb/ct/wb/wt form) and a camera that
                    frames it (atomically)
  --volumes N       exactly N stacked volumes, [1, 8] (default: 1 to 3, whichever fits best for its size)
  --height METRES   the tree's height from trunk base to top, [0.01, 200] (default 10): the image's scale
  --json            print {"image", "mask", "metres_per_pixel", "crown_start", "volumes": [{"cb", "ct",
                    "wb", "wt", "rows"}], "fit_error": {"rms_m", "relative", "by_count"}, "file"}
Exit codes: 0 ok, 2 bad input (a missing or unreadable image, no tree found, a bad option), 1 a failed write.
)";

// --height's range (the usage above says the same): from a 1 cm seedling to beyond the tallest trees.
constexpr double kMinHeight = 0.01, kMaxHeight = 200;

bool parseMetres(const std::string& text, double& out)
{
    errno = 0;
    char* end = nullptr;
    out = std::strtod(text.c_str(), &end);
    return !text.empty() && end == text.c_str() + text.size() && errno == 0 && std::isfinite(out);
}

nlohmann::ordered_json vec3(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }

} // namespace

int runFit(int argc, char** argv)
{
    CliArgs args(argc, argv, {"o", "volumes", "height"}, {"json", "help"});
    if (args.flag("help")) {
        std::fputs(kFitUsage, stdout);
        return 0;
    }
    const int volumes = int(args.integer("volumes", 0, 1, 8));
    if (!args.ok() || args.positional().size() != 1) {
        std::fprintf(stderr, "sylva fit: %s\n\n%s", args.ok() ? "expected one PHOTO" : args.error().c_str(), kFitUsage);
        return 2;
    }
    double height = 10;
    if (std::optional<std::string> text = args.value("height")) {
        if (!parseMetres(*text, height) || !(height >= kMinHeight && height <= kMaxHeight)) {
            std::fprintf(stderr, "sylva fit: --height must be a number of metres in [%g, %g], got '%s'\n", kMinHeight,
                         kMaxHeight, text->c_str());
            return 2;
        }
    }
    const std::string photo = args.positional()[0];
    const std::optional<std::string> outPath = args.value("o");
    if (std::string problem = outPath ? scene::destinationProblem(*outPath) : ""; !problem.empty()) {
        std::fprintf(stderr, "sylva fit: %s\n", problem.c_str());
        return 2;
    }

    ImageLoadResult loaded = loadImage(photo);
    if (!loaded.image) {
        std::fprintf(stderr, "%s: %s\n", photo.c_str(), loaded.error.c_str());
        return 2;
    }
    const Mask mask = silhouetteMask(*loaded.image);
    const FitResult fit = fitVolumes(mask, {.volumes = volumes, .heightMetres = height});
    if (!fit.ok) {
        std::fprintf(stderr, "%s: %s\n", photo.c_str(), fit.error.c_str());
        return 2;
    }

    if (outPath) {
        const scene::Scene doc = fittedScene(fit);
        // The saver writes what the loader reads back; check it anyway, so a fit never leaves a scene
        // that does not load.
        const std::string text = scene::serializeScene(doc);
        scene::LoadResult check = scene::parseScene(text, *outPath);
        if (!check.scene) {
            std::fprintf(stderr, "sylva fit: internal error: the fitted scene does not load: %s\n",
                         scene::formatError(check.errors[0]).c_str());
            return 1;
        }
        scene::WriteResult w = scene::saveScene(doc, *outPath);
        if (!w.ok) {
            std::fprintf(stderr, "sylva fit: cannot write %s: %s\n", outPath->c_str(), w.error.c_str());
            return 1;
        }
    }

    const char* source = mask.source == MaskSource::Alpha ? "alpha" : "background";
    if (args.flag("json")) {
        nlohmann::ordered_json out;
        out["image"] = photo;
        out["mask"] = source;
        out["pixels"] = mask.area();
        out["metres_per_pixel"] = fit.metresPerPixel;
        out["crown_start"] = fit.crownStart;
        nlohmann::ordered_json list = nlohmann::ordered_json::array();
        for (const FittedVolume& v : fit.volumes)
            list.push_back({{"cb", vec3(v.cb)}, {"ct", vec3(v.ct)}, {"wb", v.wb}, {"wt", v.wt},
                            {"rows", {v.rowTop, v.rowBottom}}});
        out["volumes"] = std::move(list);
        out["fit_error"] = {{"rms_m", fit.rmsError}, {"relative", fit.relativeError}, {"by_count", fit.errorByCount}};
        out["file"] = outPath ? nlohmann::ordered_json(*outPath) : nlohmann::ordered_json(nullptr);
        std::printf("%s\n", out.dump(2).c_str());
        return 0;
    }
    std::printf("%s: tree of %d rows (mask from %s), %.4f m per pixel, crown from %.2f m\n", photo.c_str(),
                fit.rowBottom - fit.rowTop + 1, source, fit.metresPerPixel, fit.crownStart * fit.volumes[0].ct[1]);
    for (size_t k = 0; k < fit.volumes.size(); ++k) {
        const FittedVolume& v = fit.volumes[k];
        std::printf("  volume %zu: cb [%.2f, %.2f, 0], ct [%.2f, %.2f, 0], wb %.2f m, wt %.2f m\n", k, v.cb[0], v.cb[1],
                    v.ct[0], v.ct[1], v.wb, v.wt);
    }
    std::printf("  fit error %.3f m RMS (%.1f%% of the widest row)%s%s\n", fit.rmsError, 100 * fit.relativeError,
                outPath ? ", wrote " : "", outPath ? outPath->c_str() : "");
    return 0;
}

} // namespace sylva
