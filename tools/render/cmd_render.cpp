// sylva render: a scene rendered headless into a PNG, bit for bit the same on every run.
#include "cli/command_table.h"
#include "render/render_session.h"

#include "bench/bench_stats.h"
#include "bench/process_usage.h"

#include "engine/textures/texture_gen.h"
#include "growth/scene/atomic_file.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>

namespace sylva {

namespace {

const char* kRenderUsage = R"(usage: sylva render SCENE -o OUT.png [--width W] [--height H] [--camera NAME]
                    [--frames N] [--time-step DT] [--device D] [--validate] [--no-shadows]
                    [--wind-shadow-hz HZ] [--json]

Renders SCENE headless (no window needed; Mesa's lavapipe works) into an opaque PNG.
  --width, --height   image size in pixels (default 1280 x 720)
  --camera NAME       one of the scene's cameras (default: its first, or a view framing the scene)
  --frames N          render N frames and save the last (default 1); frames advance by --time-step
  --time-step DT      seconds per frame (default 1/60); time never comes from the clock. The scene's
                      wind moves with it
  --wind-shadow-hz HZ with wind, re-render the shadow map HZ times a second of that time so shadows
                      follow the sway (default 0: shadows of the trees at rest)
  --device D          lavapipe, a 0-based device index (digits only), or a name substring (any case);
                      default: the best GPU
  --lod N             draw every tree at one level of detail: 0 full, 1 reduced, 2 impostor
                      (default: chosen per tree from its size on screen)
  --validate          run under the Khronos validation layer; validation errors make it fail
  --json              print {"device", "frame_ms", "draw_calls", "triangles", "validation_errors", "peak_rss_kib", ...}
)";

struct RenderRequest {
    RenderSetup setup;
    std::string output;
    int frames = 1;
    double timeStep = 1.0 / 60.0;
    bool json = false;
};

struct RenderOutcome {
    engine::FrameStats stats;
    std::vector<double> frameMs;
    std::string device;
    size_t trees = 0;
    double growSeconds = 0;
    uint32_t validationErrors = 0;
};

// Parses the options: nothing to go on, else the exit code (help printed, or a usage error).
std::optional<int> parseRequest(int argc, char** argv, RenderRequest& r)
{
    CliArgs args(argc, argv, {"o", "output", "width", "height", "camera", "frames", "time-step", "device", "lod", "wind-shadow-hz"},
                 {"validate", "no-shadows", "json", "help"});
    if (args.flag("help"))
        return printHelp(kRenderUsage);
    if (!args.ok()) // an unknown option or an empty value, before any value is read
        return usageError("render", args.error(), kRenderUsage);
    r.frames = int(args.integer("frames", 1, 1, 100000));
    std::optional<std::string> output = args.value("o") ? args.value("o") : args.value("output");
    if (std::optional<std::string> dt = args.value("time-step")) {
        char* end = nullptr;
        r.timeStep = std::strtod(dt->c_str(), &end);
        if (end == dt->c_str() || *end != '\0' || !(r.timeStep > 0) || r.timeStep > 10)
            return usageError("render", "--time-step must be a number of seconds in (0, 10], not '" + *dt + "'",
                              kRenderUsage);
    }
    if (!parseRenderSetup(args, r.setup) || args.positional().size() != 1 || !output)
        return usageError("render", !args.ok() ? args.error() : !output ? "missing -o OUT.png" : "expected one SCENE",
                          kRenderUsage);
    r.setup.scenePath = args.positional()[0];
    r.output = *output;
    r.json = args.flag("json");
    if (std::string problem = scene::destinationProblem(r.output); !problem.empty()) {
        std::fprintf(stderr, "sylva render: %s\n", problem.c_str());
        return 2;
    }
    return std::nullopt;
}

void printOutcome(const RenderRequest& r, const RenderOutcome& o)
{
    if (!r.json) {
        std::printf("%s: %ux%u, %zu trees, %llu triangles, %u draw calls, %.2f ms per frame\n", r.output.c_str(),
                    r.setup.width, r.setup.height, o.trees, (unsigned long long)o.stats.triangles, o.stats.drawCalls,
                    o.frameMs.back());
        return;
    }
    nlohmann::ordered_json out;
    out["file"] = r.output;
    out["device"] = o.device;
    out["width"] = r.setup.width;
    out["height"] = r.setup.height;
    out["frames"] = r.frames;
    out["simulated_seconds"] = r.frames * r.timeStep;
    out["frame_ms"] = o.frameMs.back();
    out["median_frame_ms"] = percentile(o.frameMs, 0.5);
    out["draw_calls"] = o.stats.drawCalls;
    out["triangles"] = o.stats.triangles;
    out["trees"] = o.trees;
    out["grow_seconds"] = o.growSeconds;
    out["validation_errors"] = o.validationErrors;
    out["peak_rss_kib"] = peakResidentKiB(); // the process so far: growth, device, every frame
    std::printf("%s\n", out.dump(2).c_str());
}

} // namespace

int runRender(int argc, char** argv)
{
    RenderRequest r;
    if (std::optional<int> rc = parseRequest(argc, argv, r))
        return *rc;
    RenderSession s;
    if (int rc = openRenderSession(r.setup, s))
        return rc;
    RenderOutcome o;
    for (int f = 0; f < r.frames; ++f) {
        // The animation clock: frame f shows time f * timeStep (the wind's).
        s.renderer->setTime(double(f) * r.timeStep);
        auto t0 = BenchClock::now();
        o.stats = s.target->renderFrame(*s.renderer, s.camera, f + 1 == r.frames);
        o.frameMs.push_back(millisecondsSince(t0));
    }
    std::vector<uint8_t> png = engine::encodePng({int(r.setup.width), int(r.setup.height), s.target->pixels()});
    scene::WriteResult written =
        scene::writeFileAtomic(r.output, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()), {});
    o.device = s.device.name;
    o.trees = s.grown.trees.size();
    o.growSeconds = s.grown.growSeconds;
    s.close();
    o.validationErrors = engine::validationErrorCount();
    if (!written.ok) {
        std::fprintf(stderr, "%s: %s\n", r.output.c_str(), written.error.c_str());
        return 1; // the destination was checked before rendering: this is a failed write
    }
    printOutcome(r, o);
    if (r.setup.validate && o.validationErrors > 0) {
        std::fprintf(stderr, "sylva render: %u validation errors\n", o.validationErrors);
        return 1;
    }
    return 0;
}

} // namespace sylva
