// sylva bench render: frame times of a scene at its camera, along a scripted fly-through (--fly), and
// while the tree nearest the camera is edited every frame (--edits).
#include "bench/bench_stats.h"
#include "cli/command_table.h"
#include "grown/live_forest.h"
#include "grown/volume_edits.h"
#include "render/render_session.h"

#include "growth/scene/terrain.h"

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

namespace sylva {

namespace {

const char* kBenchRenderUsage = R"(usage: sylva bench render [--scene S] [--frames N] [--width W] [--height H]
                          [--camera NAME] [--device D] [--lod N] [--no-shadows] [--wind-shadow-hz HZ] [--fly] [--edits]
                          [--species-edit] [--json]

Renders N frames (default 30, after 3 warm-up frames) of SCENE (default scenes/forest.json) and
reports the median and 95th-percentile frame time, triangles and draw calls per frame, and how many
trees each level of detail drew. --fly renders N more frames along a scripted 60 m fly-through from
the camera. --edits renders N more frames while the tree nearest the camera is edited every frame
and regrows in the background, and compares their frame times with the idle ones. --species-edit
edits the scene's first species once (its first template's widths by 1.1) and renders frames until all
of its trees have regrown and been swapped in, as the window does: the time to the last swap and the
frame times meanwhile against the idle ones. --wind-shadow-hz re-renders the shadow map HZ times a
second of the wind's time (frames step 1/60 s) so that shadows follow a scene's wind; default 0: the
rest pose's map.
)";

struct RenderTimes {
    double firstMs = 0;
    bool firstRendersShadows = false;
    engine::FrameStats stats;
    std::vector<double> idle, fly, editing, species;
    uint64_t editSwaps = 0;
    double speciesSettleMs = 0;
    std::vector<double> speciesSwapMs; // of each frame's time, in LiveForest::update
    uint64_t speciesSwaps = 0;
};

// The first frame, two warm-up frames, then `frames` timed ones at the scene's camera.
void timeIdle(RenderSession& s, int frames, RenderTimes& t)
{
    auto t0 = BenchClock::now();
    t.firstRendersShadows = s.target->renderFrame(*s.renderer, s.camera, false).shadowRendered;
    t.firstMs = millisecondsSince(t0);
    for (int i = 0; i < 2; ++i)
        s.target->renderFrame(*s.renderer, s.camera, false);
    for (int f = 0; f < frames; ++f) {
        s.renderer->setTime(double(f) / 60.0); // the wind moves as it would at 60 fps
        t0 = BenchClock::now();
        t.stats = s.target->renderFrame(*s.renderer, s.camera, false);
        t.idle.push_back(millisecondsSince(t0));
    }
}

// A scripted fly-through: 60 m forward at eye height over the terrain while turning 90 degrees, the
// shadow region following. Frame f of N is at a fixed place on the path (never the clock).
void timeFly(RenderSession& s, int frames, RenderTimes& t)
{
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
        auto t0 = BenchClock::now();
        s.target->renderFrame(*s.renderer, c, false);
        t.fly.push_back(millisecondsSince(t0));
    }
}

size_t nearestTree(const GrownScene& grown, glm::vec3 to)
{
    size_t nearest = 0;
    float best = INFINITY;
    for (size_t i = 0; i < grown.trees.size(); ++i) {
        float d = glm::length(glm::vec3(grown.trees[i].position) - to);
        if (d < best) {
            best = d;
            nearest = i;
        }
    }
    return nearest;
}

// The frames again while the tree nearest the camera is edited every frame (its lower volume's top
// widened and narrowed in turn), regrowing in the background: the frame time must stay close to the
// idle one, since no frame waits for a regrowth.
void timeEdits(RenderSession& s, int frames, RenderTimes& t)
{
    const uint32_t id = s.grown.trees[nearestTree(s.grown, s.camera.position)].id;
    LiveForest live(s.grown, s.renderer.get());
    auto start = BenchClock::now();
    for (int f = 0; f < frames; ++f) {
        // As in the window: swap in what finished, draw, then take the frame's edit.
        auto t0 = BenchClock::now();
        live.update(secondsSince(start), 1e9); // shadows refresh after edits settle
        s.target->renderFrame(*s.renderer, s.camera, false);
        std::optional<scene::Tree> tree = documentTree(live.document(), id);
        if (tree && !tree->volumes.empty()) {
            scene::Frustum fr = frustumOf(tree->volumes[0]);
            live.apply(reshapeVolume(id, 0, tree->volumes[0], fr.wb, fr.wt * (f % 2 ? 1.0 / 1.05 : 1.05), fr.ct));
        }
        t.editing.push_back(millisecondsSince(t0));
    }
    t.editSwaps = live.swaps();
}

// One species edit in the window: frames go on while its trees regrow on the other cores and stream in.
void timeSpeciesEdit(RenderSession& s, RenderTimes& t)
{
    if (s.grown.scene.species.empty())
        return;
    LiveForest live(s.grown, s.renderer.get());
    live.setViewpoint(s.camera.position);
    scene::Species edited = s.grown.scene.species[0];
    for (scene::Range* r : {&edited.volumes[0].bottomWidth, &edited.volumes[0].topWidth})
        *r = {r->min * 1.1, r->max * 1.1};
    auto start = BenchClock::now();
    if (!live.apply(scene::SetSpecies{edited}).empty())
        return;
    while (secondsSince(start) < 120) {
        auto t0 = BenchClock::now();
        live.setViewpoint(s.camera.position);
        live.update(secondsSince(start), 1e9); // shadows wait for the edits to settle
        const double swapMs = millisecondsSince(t0);
        s.target->renderFrame(*s.renderer, s.camera, false);
        t.species.push_back(millisecondsSince(t0));
        t.speciesSwapMs.push_back(swapMs);
        if (live.pending() == 0 && live.swaps() > 0) {
            live.update(secondsSince(start), 1e9);
            break;
        }
    }
    t.speciesSettleMs = millisecondsSince(start);
    t.speciesSwaps = live.swaps();
}

void printJson(const RenderSetup& setup, const RenderSession& s, int frames, const RenderTimes& t)
{
    nlohmann::ordered_json out;
    out["benchmark"] = "render";
    if (!t.fly.empty()) {
        out["fly_median_ms"] = percentile(t.fly, 0.5);
        out["fly_p95_ms"] = percentile(t.fly, 0.95);
    }
    if (!t.editing.empty()) {
        out["editing_median_ms"] = percentile(t.editing, 0.5);
        out["editing_p95_ms"] = percentile(t.editing, 0.95);
        out["editing_swaps"] = t.editSwaps;
    }
    if (!t.species.empty()) {
        out["species_edit_settle_ms"] = t.speciesSettleMs;
        out["species_edit_trees"] = t.speciesSwaps;
        out["species_edit_frames"] = t.species.size();
        out["species_edit_median_ms"] = percentile(t.species, 0.5);
        out["species_edit_p95_ms"] = percentile(t.species, 0.95);
        out["species_edit_update_median_ms"] = percentile(t.speciesSwapMs, 0.5);
    }
    const double median = percentile(t.idle, 0.5);
    out["scene"] = setup.scenePath;
    out["device"] = s.device.name;
    out["width"] = setup.width;
    out["height"] = setup.height;
    out["frames"] = frames;
    out["median_ms"] = median;
    out["p95_ms"] = percentile(t.idle, 0.95);
    out["fps"] = 1000.0 / median;
    out["triangles"] = t.stats.triangles;
    out["draw_calls"] = t.stats.drawCalls;
    const engine::LodStats& lod = s.renderer->lodStats();
    out["lod"] = {{"instances", {lod.instances[0], lod.instances[1], lod.instances[2]}},
                  {"triangles", {lod.triangles[0], lod.triangles[1], lod.triangles[2]}},
                  {"leaves", {lod.leaves[0], lod.leaves[1]}},
                  {"culled", lod.culled},
                  {"groundCover", lod.groundCover}};
    out["first_frame_ms"] = t.firstMs;
    out["first_frame_renders_shadows"] = t.firstRendersShadows;
    out["trees"] = s.grown.trees.size();
    std::printf("%s\n", out.dump(2).c_str());
}

void printText(const RenderSetup& setup, const RenderSession& s, int frames, const RenderTimes& t)
{
    const double median = percentile(t.idle, 0.5);
    std::printf("bench render: %s at %ux%u on %s, median of %d frames\n", setup.scenePath.c_str(), setup.width,
                setup.height, s.device.name.c_str(), frames);
    std::printf("  %.2f ms per frame (p95 %.2f ms, %.1f fps), %llu triangles, %u draw calls per frame\n", median,
                percentile(t.idle, 0.95), 1000.0 / median, (unsigned long long)t.stats.triangles, t.stats.drawCalls);
    const engine::LodStats& lod = s.renderer->lodStats();
    std::printf("  level of detail: %u full (%llu triangles, %llu leaves), %u reduced (%llu, %llu leaves), %u "
                "impostors (%llu), %u culled\n",
                lod.instances[0], (unsigned long long)lod.triangles[0], (unsigned long long)lod.leaves[0],
                lod.instances[1], (unsigned long long)lod.triangles[1], (unsigned long long)lod.leaves[1],
                lod.instances[2], (unsigned long long)lod.triangles[2], lod.culled);
    if (lod.groundCover > 0)
        std::printf("  ground cover: %u tufts drawn\n", lod.groundCover);
    std::printf("  first frame (with the shadow map) %.2f ms\n", t.firstMs);
    if (!t.fly.empty())
        std::printf("  along a 60 m fly-through path: %.2f ms per frame (p95 %.2f ms, %.1f fps)\n",
                    percentile(t.fly, 0.5), percentile(t.fly, 0.95), 1000.0 / percentile(t.fly, 0.5));
    if (!t.editing.empty())
        std::printf("  while editing a tree every frame: %.2f ms per frame (p95 %.2f ms, %.0f%% of idle), %llu "
                    "regrown meshes swapped in\n",
                    percentile(t.editing, 0.5), percentile(t.editing, 0.95),
                    100.0 * percentile(t.editing, 0.95) / percentile(t.idle, 0.95), (unsigned long long)t.editSwaps);
    if (!t.species.empty())
        std::printf("  one species edit: %llu trees regrown and swapped in %.0f ms, over %zu frames of %.2f ms "
                    "(p95 %.2f ms, %.0f%% of idle)\n",
                    (unsigned long long)t.speciesSwaps, t.speciesSettleMs, t.species.size(), percentile(t.species, 0.5),
                    percentile(t.species, 0.95), 100.0 * percentile(t.species, 0.95) / percentile(t.idle, 0.95));
}

} // namespace

int runBenchRender(int argc, char** argv)
{
    CliArgs args(argc, argv, {"scene", "frames", "width", "height", "camera", "device", "lod", "wind-shadow-hz"},
                 {"validate", "no-shadows", "edits", "fly", "species-edit", "json", "help"});
    if (args.flag("help"))
        return printHelp(kBenchRenderUsage);
    RenderSetup setup;
    int frames = int(args.integer("frames", 30, 1, 100000));
    if (!parseRenderSetup(args, setup) || !args.positional().empty())
        return usageError("bench render", args.ok() ? "unexpected argument" : args.error(), kBenchRenderUsage);
    setup.scenePath = args.value("scene").value_or(findDataFile("scenes/forest.json"));
    RenderSession s;
    if (int rc = openRenderSession(setup, s))
        return rc;
    RenderTimes t;
    timeIdle(s, frames, t);
    if (args.flag("fly"))
        timeFly(s, frames, t);
    if (args.flag("edits"))
        timeEdits(s, frames, t);
    if (args.flag("species-edit"))
        timeSpeciesEdit(s, t);
    (args.flag("json") ? printJson : printText)(setup, s, frames, t);
    return 0;
}

} // namespace sylva
