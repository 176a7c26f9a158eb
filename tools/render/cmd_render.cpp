// sylva render: a scene rendered headless into a PNG; sylva bench render: frame times.
#include "cli/cli_args.h"
#include "bench/bench_stats.h"
#include "cli/commands.h"
#include "grown/live_forest.h"
#include "grown/render_scene.h"
#include "grown/volume_edits.h"

#include "engine/headless.h"
#include "growth/scene/terrain.h"
#include "engine/textures/texture_gen.h"
#include "engine/vk/device.h"
#include "growth/scene/atomic_file.h"

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace sylva {

namespace {

const char* kRenderUsage = R"(usage: sylva render SCENE -o OUT.png [--width W] [--height H] [--camera NAME]
                    [--frames N] [--time-step DT] [--device D] [--validate] [--no-shadows] [--json]

Renders SCENE headless (no window needed; Mesa's lavapipe works) into an opaque PNG.
  --width, --height   image size in pixels (default 1280 x 720)
  --camera NAME       one of the scene's cameras (default: its first, or a view framing the scene)
  --frames N          render N frames and save the last (default 1); frames advance by --time-step
  --time-step DT      seconds per frame (default 1/60); time never comes from the clock
  --device D          lavapipe, a device index or a name substring (default: the best GPU)
  --lod N             draw every tree at one level of detail: 0 full, 1 reduced, 2 impostor
                      (default: chosen per tree from its size on screen)
  --validate          run under the Khronos validation layer; validation errors make it fail
  --json              print {"device", "frame_ms", "draw_calls", "triangles", "validation_errors", ...}
)";

const char* kBenchRenderUsage = R"(usage: sylva bench render [--scene S] [--frames N] [--width W] [--height H]
                          [--camera NAME] [--device D] [--lod N] [--no-shadows] [--fly] [--edits] [--json]

Renders N frames (default 30, after 3 warm-up frames) of SCENE (default scenes/forest.json) and
reports the median and 95th-percentile frame time, triangles and draw calls per frame, and how many
trees each level of detail drew. --fly renders N more frames along a scripted 60 m fly-through from
the camera. --edits renders N more frames while the tree nearest the camera is edited every frame
and regrows in the background, and compares their frame times with the idle ones.
)";

using Clock = std::chrono::steady_clock;

struct RenderSetup {
    std::string scenePath;
    uint32_t width = 1280, height = 720;
    std::string camera;
    std::string device;
    bool validate = false;
    bool shadows = true;
    int forcedLod = -1; // --lod: draw every tree at this level (0 full, 1 reduced, 2 impostor)
};


// Grows the scene and prepares a device, a renderer and an offscreen target. Prints errors itself.
struct RenderSession {
    GrownScene grown;
    engine::Device device;
    std::unique_ptr<engine::Renderer> renderer;
    std::unique_ptr<engine::OffscreenTarget> target;
    engine::Camera camera;

    ~RenderSession()
    {
        target.reset();
        renderer.reset();
        if (device.device)
            engine::destroyDevice(device);
    }
};

int openSession(const RenderSetup& setup, RenderSession& s)
{
    std::vector<std::string> errors;
    if (!growScene(setup.scenePath, {}, s.grown, errors)) {
        for (const std::string& e : errors)
            std::fprintf(stderr, "%s\n", e.c_str());
        return 2;
    }
    std::optional<engine::Camera> camera = sceneCamera(s.grown, setup.camera);
    if (!camera) {
        std::fprintf(stderr, "%s: no camera named '%s'\n", setup.scenePath.c_str(), setup.camera.c_str());
        return 2;
    }
    s.camera = *camera;
    engine::DeviceOptions deviceOptions;
    deviceOptions.validation = setup.validate;
    deviceOptions.choice = setup.device;
    s.device = engine::createDevice(deviceOptions);
    std::fprintf(stderr, "device: %s (%s)\n", s.device.name.c_str(), s.device.driver.c_str());
    engine::RendererOptions rendererOptions;
    rendererOptions.framesInFlight = 1;
    s.renderer = std::make_unique<engine::Renderer>(s.device, rendererOptions);
    uploadScene(s.grown, *s.renderer);
    engine::Lighting lighting = sceneLighting(s.grown);
    lighting.shadows = setup.shadows;
    s.renderer->setLighting(lighting);
    s.renderer->forceLod(setup.forcedLod);
    s.target = std::make_unique<engine::OffscreenTarget>(s.device, setup.width, setup.height);
    return 0;
}

bool parseSetup(CliArgs& args, RenderSetup& setup)
{
    setup.width = uint32_t(args.integer("width", 1280, 16, 16384));
    setup.height = uint32_t(args.integer("height", 720, 16, 16384));
    setup.camera = args.value("camera").value_or("");
    setup.device = args.value("device").value_or("");
    setup.validate = args.flag("validate");
    setup.shadows = !args.flag("no-shadows");
    setup.forcedLod = int(args.integer("lod", -1, 0, 2));
    return args.ok();
}

} // namespace

int runRender(int argc, char** argv)
{
    CliArgs args(argc, argv, {"o", "output", "width", "height", "camera", "frames", "time-step", "device", "lod"},
                 {"validate", "no-shadows", "json", "help"});
    if (args.flag("help")) {
        std::fputs(kRenderUsage, stdout);
        return 0;
    }
    RenderSetup setup;
    int frames = int(args.integer("frames", 1, 1, 100000));
    std::optional<std::string> output = args.value("o") ? args.value("o") : args.value("output");
    double timeStep = 1.0 / 60.0;
    if (std::optional<std::string> dt = args.value("time-step")) {
        char* end = nullptr;
        timeStep = std::strtod(dt->c_str(), &end);
        if (end == dt->c_str() || *end != '\0' || !(timeStep > 0) || timeStep > 10) {
            std::fprintf(stderr, "sylva render: --time-step must be a number of seconds in (0, 10], not '%s'\n",
                         dt->c_str());
            return 2;
        }
    }
    if (!parseSetup(args, setup) || args.positional().size() != 1 || !output) {
        std::fprintf(stderr, "sylva render: %s\n\n%s",
                     !args.ok() ? args.error().c_str() : !output ? "missing -o OUT.png" : "expected one SCENE",
                     kRenderUsage);
        return 2;
    }
    setup.scenePath = args.positional()[0];

    RenderSession s;
    if (int rc = openSession(setup, s))
        return rc;
    engine::FrameStats stats;
    std::vector<double> frameMs;
    for (int f = 0; f < frames; ++f) {
        // The animation clock: frame f shows time f * timeStep (nothing in the scene moves yet).
        auto t0 = Clock::now();
        stats = s.target->renderFrame(*s.renderer, s.camera, f + 1 == frames);
        frameMs.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    double simulated = frames * timeStep;
    std::vector<uint8_t> png = engine::encodePng({int(setup.width), int(setup.height), s.target->pixels()});
    scene::WriteResult written =
        scene::writeFileAtomic(*output, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()), {});
    const std::string deviceName = s.device.name;
    s.target.reset();
    s.renderer.reset();
    engine::destroyDevice(s.device); // leak errors are reported here, so count after it
    uint32_t validationErrors = engine::validationErrorCount();
    if (!written.ok) {
        std::fprintf(stderr, "%s: %s\n", output->c_str(), written.error.c_str());
        return 2;
    }
    if (args.flag("json")) {
        nlohmann::ordered_json out;
        out["file"] = *output;
        out["device"] = deviceName;
        out["width"] = setup.width;
        out["height"] = setup.height;
        out["frames"] = frames;
        out["simulated_seconds"] = simulated;
        out["frame_ms"] = frameMs.back();
        out["median_frame_ms"] = percentile(frameMs, 0.5);
        out["draw_calls"] = stats.drawCalls;
        out["triangles"] = stats.triangles;
        out["trees"] = s.grown.trees.size();
        out["grow_seconds"] = s.grown.growSeconds;
        out["validation_errors"] = validationErrors;
        std::printf("%s\n", out.dump(2).c_str());
    } else {
        std::printf("%s: %ux%u, %zu trees, %llu triangles, %u draw calls, %.2f ms per frame\n", output->c_str(),
                    setup.width, setup.height, s.grown.trees.size(), (unsigned long long)stats.triangles,
                    stats.drawCalls, frameMs.back());
    }
    if (setup.validate && validationErrors > 0) {
        std::fprintf(stderr, "sylva render: %u validation errors\n", validationErrors);
        return 1;
    }
    return 0;
}

int runBenchRender(int argc, char** argv)
{
    CliArgs args(argc, argv, {"scene", "frames", "width", "height", "camera", "device", "lod"},
                 {"validate", "no-shadows", "edits", "fly", "json", "help"});
    if (args.flag("help")) {
        std::fputs(kBenchRenderUsage, stdout);
        return 0;
    }
    RenderSetup setup;
    int frames = int(args.integer("frames", 30, 1, 100000));
    if (!parseSetup(args, setup) || !args.positional().empty()) {
        std::fprintf(stderr, "sylva bench render: %s\n\n%s", args.ok() ? "unexpected argument" : args.error().c_str(),
                     kBenchRenderUsage);
        return 2;
    }
    setup.scenePath = args.value("scene").value_or(findDataFile("scenes/forest.json"));
    RenderSession s;
    if (int rc = openSession(setup, s))
        return rc;
    engine::FrameStats stats;
    auto t0 = Clock::now();
    engine::FrameStats first = s.target->renderFrame(*s.renderer, s.camera, false);
    double firstMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    for (int i = 0; i < 2; ++i)
        s.target->renderFrame(*s.renderer, s.camera, false);
    std::vector<double> frameMs;
    for (int f = 0; f < frames; ++f) {
        t0 = Clock::now();
        stats = s.target->renderFrame(*s.renderer, s.camera, false);
        frameMs.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    double median = percentile(frameMs, 0.5);

    // --fly: a scripted fly-through, the frames again along a path from the camera: 60 m forward at
    // eye height over the terrain while turning 90 degrees, the shadow region following. Frame f of N
    // is at a fixed place on the path (time comes from the frame count, never the clock).
    std::vector<double> flyFrameMs;
    if (args.flag("fly")) {
        engine::Camera c = s.camera;
        glm::vec3 forward = c.forward;
        forward.y = 0;
        forward = glm::length(forward) > 1e-4f ? glm::normalize(forward) : glm::vec3(0, 0, 1);
        for (int f = 0; f < frames; ++f) {
            float u = frames > 1 ? float(f) / float(frames - 1) : 0.0f;
            float turn = 1.5707963f * u;
            glm::vec3 heading(forward.x * std::cos(turn) - forward.z * std::sin(turn), 0,
                              forward.x * std::sin(turn) + forward.z * std::cos(turn));
            c.position = s.camera.position + forward * (60.0f * u);
            c.position.y = terrainHeight(s.grown.scene, c.position.x, c.position.z) + 2.0f;
            c.forward = glm::normalize(heading + glm::vec3(0, 0.05f, 0));
            t0 = Clock::now();
            s.target->renderFrame(*s.renderer, c, false);
            flyFrameMs.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        }
    }

    // --edits: the same frames again while the tree nearest the camera is edited every frame (its
    // lower volume's top widened and narrowed in turn), regrowing in the background: the frame time
    // must stay close to the idle one, since no frame waits for a regrowth.
    std::vector<double> editFrameMs;
    uint64_t editSwaps = 0;
    if (args.flag("edits")) {
        size_t nearest = 0;
        float best = INFINITY;
        for (size_t i = 0; i < s.grown.trees.size(); ++i) {
            float d = glm::length(glm::vec3(s.grown.trees[i].position) - s.camera.position);
            if (d < best) {
                best = d;
                nearest = i;
            }
        }
        const uint32_t id = s.grown.trees[nearest].id;
        LiveForest live(s.grown, *s.renderer);
        auto start = Clock::now();
        for (int f = 0; f < frames; ++f) {
            // As in the window: swap in what finished, draw, then take the frame's edit.
            t0 = Clock::now();
            live.update(std::chrono::duration<double>(t0 - start).count(), 1e9); // shadows refresh after edits settle
            s.target->renderFrame(*s.renderer, s.camera, false);
            std::optional<scene::Tree> tree = documentTree(live.document(), id);
            if (tree && !tree->volumes.empty()) {
                scene::Frustum fr = frustumOf(tree->volumes[0]);
                live.apply(reshapeVolume(id, 0, tree->volumes[0], fr.wb, fr.wt * (f % 2 ? 1.0 / 1.05 : 1.05), fr.ct));
            }
            editFrameMs.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        }
        editSwaps = live.swaps();
    }

    if (args.flag("json")) {
        nlohmann::ordered_json out;
        out["benchmark"] = "render";
        if (!flyFrameMs.empty()) {
            out["fly_median_ms"] = percentile(flyFrameMs, 0.5);
            out["fly_p95_ms"] = percentile(flyFrameMs, 0.95);
        }
        if (!editFrameMs.empty()) {
            out["editing_median_ms"] = percentile(editFrameMs, 0.5);
            out["editing_p95_ms"] = percentile(editFrameMs, 0.95);
            out["editing_swaps"] = editSwaps;
        }
        out["scene"] = setup.scenePath;
        out["device"] = s.device.name;
        out["width"] = setup.width;
        out["height"] = setup.height;
        out["frames"] = frames;
        out["median_ms"] = median;
        out["p95_ms"] = percentile(frameMs, 0.95);
        out["fps"] = 1000.0 / median;
        out["triangles"] = stats.triangles;
        out["draw_calls"] = stats.drawCalls;
        const engine::LodStats& lod = s.renderer->lodStats();
        out["lod"] = {{"instances", {lod.instances[0], lod.instances[1], lod.instances[2]}},
                      {"triangles", {lod.triangles[0], lod.triangles[1], lod.triangles[2]}},
                      {"leaves", {lod.leaves[0], lod.leaves[1]}},
                      {"culled", lod.culled}};
        out["first_frame_ms"] = firstMs;
        out["first_frame_renders_shadows"] = first.shadowRendered;
        out["trees"] = s.grown.trees.size();
        std::printf("%s\n", out.dump(2).c_str());
    } else {
        std::printf("bench render: %s at %ux%u on %s, median of %d frames\n", setup.scenePath.c_str(), setup.width,
                    setup.height, s.device.name.c_str(), frames);
        std::printf("  %.2f ms per frame (p95 %.2f ms, %.1f fps), %llu triangles, %u draw calls per frame\n", median,
                    percentile(frameMs, 0.95), 1000.0 / median, (unsigned long long)stats.triangles, stats.drawCalls);
        const engine::LodStats& lod = s.renderer->lodStats();
        std::printf("  level of detail: %u full (%llu triangles, %llu leaves), %u reduced (%llu, %llu leaves), %u "
                    "impostors (%llu), %u culled\n",
                    lod.instances[0], (unsigned long long)lod.triangles[0], (unsigned long long)lod.leaves[0],
                    lod.instances[1], (unsigned long long)lod.triangles[1], (unsigned long long)lod.leaves[1],
                    lod.instances[2], (unsigned long long)lod.triangles[2], lod.culled);
        std::printf("  first frame (with the shadow map) %.2f ms\n", firstMs);
        if (!flyFrameMs.empty())
            std::printf("  along a 60 m fly-through path: %.2f ms per frame (p95 %.2f ms, %.1f fps)\n",
                        percentile(flyFrameMs, 0.5), percentile(flyFrameMs, 0.95),
                        1000.0 / percentile(flyFrameMs, 0.5));
        if (!editFrameMs.empty())
            std::printf("  while editing a tree every frame: %.2f ms per frame (p95 %.2f ms, %.0f%% of idle), %llu "
                        "regrown meshes swapped in\n",
                        percentile(editFrameMs, 0.5), percentile(editFrameMs, 0.95),
                        100.0 * percentile(editFrameMs, 0.95) / percentile(frameMs, 0.95),
                        (unsigned long long)editSwaps);
    }
    return 0;
}

} // namespace sylva
