// sylva view: the fly-through window. Checks the scene and its options, opens the window, grows the
// forest behind a progress bar, runs the window application (view/view_app.h) and, on exit, prints
// what the session did as one JSON line (tests read it).
#include "cli/cli_args.h"
#include "cli/command_table.h"
#include "view/grow_progress.h"
#include "view/key_bindings.h"
#include "view/view_app.h"
#include "view/window_recovery.h"

#include "grown/render_scene.h"

#include "engine/vk/vk_check.h"
#include "engine/window/window.h"
#include "growth/scene/atomic_file.h"
#include "growth/scene/scene_load.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

namespace sylva {

namespace {

const char* kViewUsage = R"(usage: sylva view [SCENE] [--device D] [--validate] [--hide-ui] [--camera NAME]
                  [--width W] [--height H] [--screenshot-dir DIR] [--save PATH] [--export PATH]
                  [--reference PHOTO] [--command-log FILE] [--recover yes|no]

Opens SCENE (default scenes/forest.json) in a window and flies through it.
  --device D          lavapipe, a 0-based device index (digits only), or a name substring (any case)
  --save PATH         where Ctrl+S saves (default: SCENE itself)
  --export PATH       where X exports (default: SCENE with .glb)
  --reference PHOTO   a reference photo as a backdrop behind the selected tree, to trace volumes
                      over (Kim 2013, Fig. 8); its panel (R) sets its opacity and scale and loads others
  --hide-ui           start with the UI and overlays hidden (H shows them)
  --command-log FILE  write every edit the window made, with its undos and redos, as a sylva-script
                      to FILE (atomically, on exit and on Ctrl+S): `sylva replay SCENE FILE` gives
                      the document the window saved
  --recover yes|no    what to do with the unsaved edits of a window on SCENE that crashed or was
                      killed (autosaved to $XDG_STATE_HOME/sylva, default ~/.local/state/sylva):
                      yes replays them on open as if made in the window (undo works), no discards
                      them; without it the window asks. yes exits 2 when they cannot be restored
                      (the file is damaged, or the scene changed and an edit no longer applies)

Keys and mouse (F1 or ? in the window shows the same list):
)";

void printUsage(std::FILE* to) { std::fprintf(to, "%s%s", kViewUsage, keyBindingsText().c_str()); }

// Bad input is reported before a window opens: the scene's problems, an unknown camera. `document` gets
// the scene as loaded.
bool checkScene(const std::string& path, const std::string& camera, scene::Scene& document)
{
    scene::FileCheck check = scene::checkFile(path);
    for (const scene::LoadError& e : check.errors)
        std::fprintf(stderr, "%s\n", scene::formatError(e).c_str());
    if (!check.errors.empty())
        return false;
    scene::LoadResult loaded = scene::loadScene(path);
    bool known = camera.empty() || !loaded.scene ||
                 std::any_of(loaded.scene->cameras.begin(), loaded.scene->cameras.end(),
                             [&](const scene::Camera& c) { return c.name == camera; });
    if (!known)
        std::fprintf(stderr, "%s: no camera named '%s'\n", path.c_str(), camera.c_str());
    if (loaded.scene)
        document = std::move(*loaded.scene);
    return known;
}

std::optional<RecoverMode> recoverMode(const std::optional<std::string>& value)
{
    if (!value)
        return RecoverMode::Ask;
    if (*value == "yes" || *value == "no")
        return *value == "yes" ? RecoverMode::Yes : RecoverMode::No;
    std::fprintf(stderr, "sylva view: --recover: expected yes or no, got '%s'\n", value->c_str());
    return std::nullopt;
}

// --recover yes and no act before the window opens; false when yes cannot (exit 2).
bool settleRecovery(WindowRecovery& recovery, RecoverMode mode)
{
    const std::optional<FoundRecovery>& found = recovery.found();
    if (!found) {
        if (mode == RecoverMode::Yes)
            std::fprintf(stderr, "sylva view: --recover yes: no unsaved edits to restore\n");
        return true;
    }
    const std::string file = found->file.string();
    if (mode == RecoverMode::Yes && !found->problem.empty()) {
        std::fprintf(stderr, "%s: cannot restore: %s (--recover no discards it)\n", file.c_str(),
                     found->problem.c_str());
        return false;
    }
    if (mode == RecoverMode::No) {
        recovery.discardFound();
        std::fprintf(stderr, "discarded the recovery file %s\n", file.c_str());
    }
    return true;
}

void printReport(const ViewReport& r, uint32_t validationErrors)
{
    auto orNull = [](const std::string& s) { return s.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(s); };
    nlohmann::ordered_json out;
    const engine::Camera& c = r.camera;
    out["camera"] = {{"position", {c.position.x, c.position.y, c.position.z}},
                     {"forward", {c.forward.x, c.forward.y, c.forward.z}},
                     {"yaw", r.yaw},
                     {"pitch", r.pitch}};
    out["frames"] = r.frames;
    out["ready_seconds"] = r.readySeconds;
    out["selected"] = r.selectedId ? nlohmann::ordered_json(*r.selectedId) : nlohmann::ordered_json();
    out["regrown"] = r.regrown;
    out["drawn_volumes"] = r.tools.drawnVolumes;
    nlohmann::ordered_json lastDrawn = nlohmann::ordered_json::array();
    for (const glm::vec3& p : r.tools.lastDrawn)
        lastDrawn.push_back({p.x, p.y, p.z});
    out["last_drawn"] = lastDrawn; // world end points of the last drawn volume: bottom line, top line
    out["sketch_edits"] = r.tools.sketchEdits;
    out["command_log_steps"] = r.logged;
    out["recovered"] = r.recovered;
    out["refused_edits"] = r.refused;
    out["last_refused"] = orNull(r.lastRefused);
    out["recovery_file"] = orNull(r.recoveryFile);
    out["autosave"] = {{"writes", r.autosave.writes},
                       {"longest_frame_ms", r.autosave.frameMs},
                       {"longest_write_ms", r.autosave.writeMs}};
    out["saved"] = orNull(r.saved);
    out["exported"] = orNull(r.exported);
    out["validation_errors"] = validationErrors;
    std::printf("%s\n", out.dump().c_str());
}

} // namespace

int runView(int argc, char** argv)
{
    const auto started = std::chrono::steady_clock::now(); // for the "ready in" line (ViewApp::reportReady)
    CliArgs args(argc, argv,
                 {"device", "camera", "width", "height", "screenshot-dir", "save", "export", "reference", "command-log",
                  "recover"},
                 {"validate", "hide-ui", "help"});
    if (args.flag("help")) {
        printUsage(stdout);
        return 0;
    }
    engine::WindowOptions windowOptions;
    windowOptions.width = int(args.integer("width", 1280, 64, 16384));
    windowOptions.height = int(args.integer("height", 720, 64, 16384));
    if (!args.ok() || args.positional().size() > 1) {
        std::fprintf(stderr, "sylva view: %s\n\n", args.ok() ? "expected at most one SCENE" : args.error().c_str());
        printUsage(stderr);
        return 2;
    }
    ViewOptions options;
    options.started = started;
    options.scene = args.positional().empty() ? findDataFile("scenes/forest.json") : args.positional()[0];
    options.camera = args.value("camera").value_or("");
    options.savePath = args.value("save").value_or(options.scene);
    options.exportPath =
        args.value("export").value_or(std::filesystem::path(options.scene).replace_extension(".glb").string());
    options.screenshotDir = args.value("screenshot-dir").value_or(".");
    options.reference = args.value("reference").value_or("");
    options.commandLog = args.value("command-log").value_or("");
    options.showUi = !args.flag("hide-ui");
    std::optional<RecoverMode> recover = recoverMode(args.value("recover"));
    if (!recover)
        return 2;
    options.recover = *recover;
    scene::Scene document;
    if (!checkScene(options.scene, options.camera, document))
        return 2;
    // Claimed before the window opens and held until it closes: the slot's lock is this window's.
    WindowRecovery recovery(options.scene, document);
    if (!settleRecovery(recovery, options.recover))
        return 2;
    // Where the window will write, when given: refused now rather than after an hour of edits.
    for (const char* flag : {"save", "export", "command-log"})
        if (std::optional<std::string> out = args.value(flag)) {
            if (std::string problem = scene::destinationProblem(*out); !problem.empty()) {
                std::fprintf(stderr, "sylva view: --%s: %s\n", flag, problem.c_str());
                return 2;
            }
        }

    windowOptions.title = "Sylva - " + options.scene;
    windowOptions.device.validation = args.flag("validate");
    windowOptions.device.choice = args.value("device").value_or("");
    ViewReport report;
    {
        engine::Window window(windowOptions);
        std::fprintf(stderr, "device: %s (%s)\n", window.device().name.c_str(), window.device().driver.c_str());
        engine::RendererOptions rendererOptions;
        rendererOptions.colorFormat = window.colorFormat();
        rendererOptions.framesInFlight = window.framesInFlight();
        engine::Renderer renderer(window.device(), rendererOptions);
        GrownScene grown;
        std::vector<std::string> errors;
        auto since = [](std::chrono::steady_clock::time_point t) {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
        };
        const auto growStart = std::chrono::steady_clock::now();
        if (!growWithProgress(window, renderer, options.scene, grown, errors)) {
            for (const std::string& e : errors)
                std::fprintf(stderr, "%s\n", e.c_str());
            return 2;
        }
        options.growSeconds = since(growStart);
        const auto uploadStart = std::chrono::steady_clock::now();
        uploadScene(grown, renderer);
        options.uploadSeconds = since(uploadStart);
        ViewApp app(window, renderer, grown, options, recovery);
        app.run();
        report = app.report();
    }
    uint32_t validationErrors = engine::validationErrorCount();
    printReport(report, validationErrors);
    return windowOptions.device.validation && validationErrors > 0 ? 1 : 0;
}

} // namespace sylva
