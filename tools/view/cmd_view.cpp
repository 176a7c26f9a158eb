// sylva view: the fly-through window. WASD + QE to fly, right mouse drag to look, wheel for speed,
// left click selects a tree, F frames it, H hides the UI and overlays, P saves a screenshot, Esc quits.
// On exit it prints the camera pose as one JSON line (tests read it).
#include "cli/cli_args.h"
#include "cli/commands.h"
#include "grown/render_scene.h"
#include "view/camera.h"
#include "view/edit_panel.h"
#include "view/volume_tool.h"
#include "view/handles.h"
#include "fit/silhouette.h"
#include "growth/scene/scene_load.h"
#include "grown/volume_edits.h"
#include "grown/live_forest.h"
#include "export/gltf_export.h"

#include "engine/textures/texture_gen.h"
#include "engine/vk/vk_check.h"
#include "engine/window/window.h"
#include "growth/scene/atomic_file.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <filesystem>
#include <chrono>
#include <thread>
#include <cstdio>

namespace sylva {

namespace {

const char* kViewUsage = R"(usage: sylva view [SCENE] [--device D] [--validate] [--hide-ui] [--camera NAME]
                  [--width W] [--height H] [--screenshot-dir DIR]

Opens SCENE (default scenes/forest.json) in a window and flies through it.
  W A S D       fly forward, left, back, right        Q E     down, up
  right drag    look around                           wheel   flying speed
  left click    select a tree, or a volume of the selected tree by its frustum;
                drag a volume's handles (end or rim points, centre) to reshape or move it
                                                      F       frame the selection
  H             hide / show the UI and overlays       P       screenshot into --screenshot-dir (default .)
  [ ]           narrow / widen the selected volume's top     , .   ... its bottom     Tab   next volume
  Ctrl+Z Ctrl+Y undo / redo                           Ctrl+S  save the scene (atomically) to --save
  V             volume tool: drag the bottom line, then the top line, of a volume stacked on the
                selected tree (on the vertical plane through its base, facing you); V again to leave
  B             independent-branch tool: click the trunk, then drag the two lines of a volume that
                grows its own sub-trunk from there (Algorithm 2)
  L             shadows on / off
  X             export the forest to glTF (--export PATH, default SCENE with .glb), in the background
  Esc           quit (the camera pose is printed as JSON)
  --save PATH   where Ctrl+S saves (default: SCENE itself)
  --reference PHOTO   a reference photo as a backdrop behind the selected tree, to trace volumes
                over (Kim 2013, Fig. 8); the panel sets its opacity and scale and loads others
)";

uint32_t rgba(float r, float g, float b, float a)
{
    auto c = [](float x) { return uint32_t(std::clamp(x, 0.0f, 1.0f) * 255.0f + 0.5f); };
    return c(r) | (c(g) << 8) | (c(b) << 16) | (c(a) << 24);
}

// A volume's wire frustum in world space: rings at the bottom and top, four side lines.
void appendFrustum(const growth::Volume& v, const scene::ExpandedTree& tree, uint32_t color,
                   std::vector<engine::LineVertex>& out)
{
    glm::vec3 a = v.axis;
    glm::vec3 ref = std::fabs(a.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    glm::vec3 e1 = glm::normalize(glm::cross(a, ref)), e2 = glm::cross(a, e1);
    auto world = [&](glm::vec3 p) { return treeToWorld(tree, p); };
    constexpr int kSegments = 32;
    for (int ring = 0; ring < 2; ++ring) {
        glm::vec3 centre = ring == 0 ? v.cb : v.ct;
        float r = 0.5f * (ring == 0 ? v.wb : v.wt);
        for (int i = 0; i < kSegments; ++i) {
            float t0 = 6.2831853f * float(i) / kSegments, t1 = 6.2831853f * float(i + 1) / kSegments;
            out.push_back({world(centre + r * (std::cos(t0) * e1 + std::sin(t0) * e2)), color});
            out.push_back({world(centre + r * (std::cos(t1) * e1 + std::sin(t1) * e2)), color});
        }
    }
    for (int i = 0; i < 4; ++i) {
        float t = 1.5707963f * float(i);
        glm::vec3 d = std::cos(t) * e1 + std::sin(t) * e2;
        out.push_back({world(v.cb + 0.5f * v.wb * d), color});
        out.push_back({world(v.ct + 0.5f * v.wt * d), color});
    }
}

// The keyboard, sampled once per frame: with GLFW's sticky keys a tap between two polls reads as
// pressed exactly once, so every key is read through here and nowhere else.
class Keys {
public:
    void sample(GLFWwindow* w)
    {
        for (int key : kKeys) {
            previous_[key] = down_[key];
            down_[key] = glfwGetKey(w, key) == GLFW_PRESS;
        }
    }
    bool held(int key) const { return down_[key]; }
    bool pressed(int key) const { return down_[key] && !previous_[key]; }

private:
    static constexpr int kKeys[] = {GLFW_KEY_W, GLFW_KEY_A, GLFW_KEY_S, GLFW_KEY_D, GLFW_KEY_Q, GLFW_KEY_E,
                                    GLFW_KEY_H, GLFW_KEY_F, GLFW_KEY_P, GLFW_KEY_Z, GLFW_KEY_Y, GLFW_KEY_ESCAPE,
                                    GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL, GLFW_KEY_LEFT_BRACKET,
                                    GLFW_KEY_RIGHT_BRACKET, GLFW_KEY_COMMA, GLFW_KEY_PERIOD, GLFW_KEY_TAB, GLFW_KEY_X, GLFW_KEY_L, GLFW_KEY_V, GLFW_KEY_B};
    bool down_[GLFW_KEY_LAST + 1] = {};
    bool previous_[GLFW_KEY_LAST + 1] = {};
};

// Fig. 8's bud points: where the trunk put out its first buds (yellow) and where first-level branches
// put out their second buds (green), as small crosses on the selected tree.
void appendBudPoints(const GrownScene& grown, size_t tree, std::vector<engine::LineVertex>& out)
{
    const scene::ExpandedTree& t = grown.trees[tree];
    const growth::Skeleton& sk = grown.results[grown.resultOfTree[tree]].skeleton;
    const uint32_t first = rgba(1, 0.9f, 0.1f, 1), second = rgba(0.2f, 1, 0.3f, 1);
    for (const growth::Branch& b : sk.branches) {
        if (b.parent < 0 || b.trunk)
            continue;
        const growth::Branch& parent = sk.branches[size_t(b.parent)];
        if (parent.level > 1)
            continue;
        uint32_t color = parent.trunk ? first : second;
        float size = parent.trunk ? 0.12f : 0.06f;
        glm::vec3 p = sk.begin(b)->position;
        for (glm::vec3 axis : {glm::vec3(size, 0, 0), glm::vec3(0, size, 0), glm::vec3(0, 0, size)}) {
            out.push_back({treeToWorld(t, p - axis), color});
            out.push_back({treeToWorld(t, p + axis), color});
        }
    }
}

} // namespace

int runView(int argc, char** argv)
{
    CliArgs args(argc, argv, {"device", "camera", "width", "height", "screenshot-dir", "save", "export", "reference"},
                 {"validate", "hide-ui", "help"});
    if (args.flag("help")) {
        std::fputs(kViewUsage, stdout);
        return 0;
    }
    int width = int(args.integer("width", 1280, 64, 16384));
    int height = int(args.integer("height", 720, 64, 16384));
    if (!args.ok() || args.positional().size() > 1) {
        std::fprintf(stderr, "sylva view: %s\n\n%s", args.ok() ? "expected at most one SCENE" : args.error().c_str(),
                     kViewUsage);
        return 2;
    }
    std::string path = args.positional().empty() ? findDataFile("scenes/forest.json") : args.positional()[0];
    std::string screenshotDir = args.value("screenshot-dir").value_or(".");
    std::string savePath = args.value("save").value_or(path);
    std::string saved, exported;
    int drawnVolumes = 0;
    std::vector<std::array<float, 3>> lastDrawn;
    std::string exportPath = args.value("export").value_or(
        std::filesystem::path(path).replace_extension(".glb").string());
    uint64_t swaps = 0;

    // Bad input is reported before a window opens; the forest then grows behind a progress bar.
    {
        scene::FileCheck check = scene::checkFile(path);
        if (!check.errors.empty()) {
            for (const scene::LoadError& e : check.errors)
                std::fprintf(stderr, "%s\n", scene::formatError(e).c_str());
            return 2;
        }
        scene::LoadResult loaded = scene::loadScene(path);
        std::string cameraName = args.value("camera").value_or("");
        bool known = cameraName.empty() || !loaded.scene ||
                     std::any_of(loaded.scene->cameras.begin(), loaded.scene->cameras.end(),
                                 [&](const scene::Camera& c) { return c.name == cameraName; });
        if (!known) {
            std::fprintf(stderr, "%s: no camera named '%s'\n", path.c_str(), cameraName.c_str());
            return 2;
        }
    }
    GrownScene grown;

    engine::WindowOptions windowOptions;
    windowOptions.width = width;
    windowOptions.height = height;
    windowOptions.title = "Sylva - " + path;
    windowOptions.device.validation = args.flag("validate");
    windowOptions.device.choice = args.value("device").value_or("");
    uint32_t validationErrors = 0;
    FlyCamera camera{engine::Camera{}};
    int frames = 0;
    std::optional<uint32_t> selected;
    {
        engine::Window window(windowOptions);
        std::fprintf(stderr, "device: %s (%s)\n", window.device().name.c_str(), window.device().driver.c_str());
        engine::RendererOptions rendererOptions;
        rendererOptions.colorFormat = window.colorFormat();
        rendererOptions.framesInFlight = window.framesInFlight();
        engine::Renderer renderer(window.device(), rendererOptions);

        // Grow the forest on a worker while the window shows its progress.
        {
            std::atomic<size_t> done{0}, total{1};
            std::atomic<bool> finished{false};
            std::vector<std::string> errors;
            bool ok = false;
            std::thread grower([&] {
                GrowSceneOptions options;
                options.progress = false;
                options.onProgress = [&](size_t d, size_t t) {
                    done = d;
                    total = t;
                };
                ok = growScene(path, options, grown, errors);
                finished = true;
            });
            while (!finished && !window.shouldClose()) {
                engine::Window::Frame frame;
                if (!window.beginFrame(frame)) {
                    glfwWaitEventsTimeout(0.05);
                    continue;
                }
                window.beginUi();
                ImGui::SetNextWindowPos(ImVec2(float(window.width()) * 0.5f - 160.0f, float(window.height()) * 0.5f - 30.0f));
                ImGui::SetNextWindowSize(ImVec2(320, 0));
                ImGui::Begin("Growing the forest", nullptr, ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
                ImGui::ProgressBar(float(done) / float(std::max<size_t>(total, 1)));
                ImGui::Text("%zu of %zu trees", size_t(done), size_t(total));
                ImGui::End();
                renderer.record(frame.cmd, frame.target, camera.camera(), frame.slot);
                window.endFrame(frame, true);
            }
            grower.join();
            if (!ok) {
                for (const std::string& e : errors)
                    std::fprintf(stderr, "%s\n", e.c_str());
                return 2;
            }
        }
        camera = FlyCamera(*sceneCamera(grown, args.value("camera").value_or("")));
        uploadScene(grown, renderer);
        engine::Lighting lighting = sceneLighting(grown);
        LiveForest live(grown, renderer);
        EditUiState editUi;
        VolumeTool volumeTool;
        VolumeHandles handles;

        // The reference photo (Fig. 8): a backdrop plane behind a tree, facing the camera.
        struct Reference {
            char path[512] = {};
            float opacity = 0.6f, scale = 1.2f;
            float aspect = 1.0f;
            bool loaded = false;
            std::string error;
        } reference;
        auto placeReference = [&] {
            size_t tree = selected ? *selected : 0;
            if (!reference.loaded || grown.trees.empty())
                return;
            Bounds b = treeBounds(grown, uint32_t(tree));
            glm::vec3 base(grown.trees[tree].position);
            float tall = (b.max.y - base.y) * reference.scale;
            glm::vec3 toViewer = -camera.camera().forward;
            toViewer.y = 0;
            toViewer = glm::length(toViewer) > 1e-4f ? glm::normalize(toViewer) : glm::vec3(0, 0, 1);
            glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0, 1, 0), toViewer));
            glm::vec3 centre = base - toViewer * (0.5f * glm::length(b.max - b.min) + 0.5f);
            float half = 0.5f * tall * reference.aspect;
            glm::vec3 corners[4] = {centre - right * half, centre + right * half,
                                    centre + right * half + glm::vec3(0, tall, 0),
                                    centre - right * half + glm::vec3(0, tall, 0)};
            renderer.placeBackdrop(corners, reference.opacity);
        };
        auto loadReference = [&](const std::string& file) {
            ImageLoadResult img = loadImage(file);
            if (!img.image) {
                reference.error = img.error;
                std::fprintf(stderr, "%s: %s\n", file.c_str(), img.error.c_str());
                return;
            }
            renderer.setBackdrop(img.image->rgba.data(), uint32_t(img.image->width), uint32_t(img.image->height));
            reference.aspect = float(img.image->width) / float(std::max(img.image->height, 1));
            reference.loaded = true;
            reference.error.clear();
            std::snprintf(reference.path, sizeof(reference.path), "%s", file.c_str());
            placeReference();
        };
        if (std::optional<std::string> photo = args.value("reference"))
            loadReference(*photo);
        // The export runs on its own thread while edits are frozen, so frames keep coming.
        struct ExportJob {
            std::thread thread;
            std::atomic<size_t> done{0}, total{0};
            std::atomic<bool> finished{false};
            std::string message;
            bool ok = false;
        } exportJob;

        bool showUi = !args.flag("hide-ui");
        Keys keys;
        bool leftWasDown = false;
        double lastX = 0, lastY = 0;
        int screenshots = 0;
        auto last = std::chrono::steady_clock::now();
        double frameMs = 0;
        engine::FrameStats stats;

        while (!window.shouldClose()) {
            engine::Window::Frame frame;
            if (!window.beginFrame(frame)) {
                glfwWaitEventsTimeout(0.05);
                continue;
            }
            auto now = std::chrono::steady_clock::now();
            float dt = std::min(std::chrono::duration<float>(now - last).count(), 0.1f);
            frameMs = 0.9 * frameMs + 0.1 * 1000.0 * dt;
            last = now;
            GLFWwindow* w = window.handle();
            ImGuiIO& io = ImGui::GetIO();

            // Fly-through controls.
            glm::vec3 move(0);
            keys.sample(w);
            bool screenshot = false;
            if (!io.WantCaptureKeyboard) {
                bool ctrl = keys.held(GLFW_KEY_LEFT_CONTROL) || keys.held(GLFW_KEY_RIGHT_CONTROL);
                if (!ctrl) {
                    move.z += keys.held(GLFW_KEY_W) ? 1.0f : 0.0f;
                    move.z -= keys.held(GLFW_KEY_S) ? 1.0f : 0.0f;
                    move.x += keys.held(GLFW_KEY_D) ? 1.0f : 0.0f;
                    move.x -= keys.held(GLFW_KEY_A) ? 1.0f : 0.0f;
                    move.y += keys.held(GLFW_KEY_E) ? 1.0f : 0.0f;
                    move.y -= keys.held(GLFW_KEY_Q) ? 1.0f : 0.0f;
                }
                if (keys.pressed(GLFW_KEY_H))
                    showUi = !showUi;
                if (keys.pressed(GLFW_KEY_F) && selected)
                    camera.frame(treeBounds(grown, *selected));
                if (keys.pressed(GLFW_KEY_ESCAPE))
                    window.requestClose();
                screenshot = keys.pressed(GLFW_KEY_P);
                if (editUi.toolRequest != 0 && selected)
                    volumeTool.setActive(true, editUi.toolRequest == 1 ? VolumeTool::Mode::Stacked
                                                                       : VolumeTool::Mode::Independent);
                editUi.toolRequest = 0;
                if (keys.pressed(GLFW_KEY_V) && selected)
                    volumeTool.setActive(!volumeTool.active(), VolumeTool::Mode::Stacked);
                if (keys.pressed(GLFW_KEY_B) && selected)
                    volumeTool.setActive(!volumeTool.active(), VolumeTool::Mode::Independent);
                if (keys.pressed(GLFW_KEY_L)) {
                    lighting.shadows = !lighting.shadows;
                    renderer.setLighting(lighting);
                }
                if (keys.pressed(GLFW_KEY_X) && !exportJob.thread.joinable()) {
                    live.setFrozen(true);
                    exportJob.done = 0;
                    exportJob.total = 1;
                    exportJob.finished = false;
                    exportJob.thread = std::thread([&] {
                        ExportInput input = makeExportInput(grown, nullptr);
                        ExportOptions options;
                        options.format = exportPath.ends_with(".gltf") ? GltfFormat::Text : GltfFormat::Binary;
                        options.progress = [&](size_t done, size_t total) {
                            exportJob.done = done;
                            exportJob.total = total;
                        };
                        ExportResult r = buildGltf(input, options);
                        scene::WriteResult written = r.ok ? writeExportFile(exportPath, r.bytes) : scene::WriteResult{false, r.error};
                        exportJob.ok = written.ok;
                        exportJob.message = written.ok ? "exported " + exportPath : "export failed: " + written.error;
                        exportJob.finished = true;
                    });
                }
                if (keys.pressed(GLFW_KEY_Z) && ctrl)
                    editUi.status = live.undo();
                if (keys.pressed(GLFW_KEY_Y) && ctrl)
                    editUi.status = live.redo();
                if (keys.pressed(GLFW_KEY_S) && ctrl) {
                    std::string error = live.save(savePath);
                    editUi.status = error.empty() ? "saved " + savePath : error;
                    if (error.empty())
                        saved = savePath;
                    else
                        std::fprintf(stderr, "save failed: %s\n", error.c_str());
                }
                for (int key : {GLFW_KEY_LEFT_BRACKET, GLFW_KEY_RIGHT_BRACKET, GLFW_KEY_COMMA, GLFW_KEY_PERIOD,
                                GLFW_KEY_TAB})
                    if (keys.pressed(key) && selected)
                        applyKeyEdit(live, grown, *selected, key, editUi);
            }
            camera.fly(move, dt);
            double x = 0, y = 0;
            glfwGetCursorPos(w, &x, &y);
            if (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS && !io.WantCaptureMouse)
                camera.look(float(x - lastX), float(y - lastY));
            if (!io.WantCaptureMouse && io.MouseWheel != 0)
                camera.changeSpeed(io.MouseWheel);
            bool leftDown = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
            if (volumeTool.active() && selected && !io.WantCaptureMouse) {
                int winW = 0, winH = 0;
                glfwGetWindowSize(w, &winW, &winH);
                if (std::optional<scene::Tree> doc = documentTree(live.document(), grown.trees[*selected].id)) {
                    std::optional<scene::Command> made = volumeTool.update(leftDown, float(x), float(y), float(winW),
                                                                          float(winH), camera.camera(), grown,
                                                                          *selected, *doc);
                    if (made) {
                        editUi.status = live.apply(*made);
                        drawnVolumes++;
                    }
                }
            } else if (selected && showUi && !io.WantCaptureMouse &&
                       [&] {
                           int winW = 0, winH = 0;
                           glfwGetWindowSize(w, &winW, &winH);
                           return handles.update(leftDown, float(x), float(y), float(winW), float(winH),
                                                 camera.camera(), grown, *selected, live, editUi);
                       }()) {
                // the press went to a volume's handle or frustum
            } else if (leftDown && !leftWasDown && !io.WantCaptureMouse) {
                int winW = 0, winH = 0;
                glfwGetWindowSize(w, &winW, &winH);
                std::optional<uint32_t> hit = pickTree(grown, camera.camera(), float(x), float(y), float(winW), float(winH));
                if (hit != selected) {
                    selected = hit;
                    uploadInstances(grown, renderer, selected);
                }
            }
            leftWasDown = leftDown;
            lastX = x;
            lastY = y;

            if (exportJob.thread.joinable() && exportJob.finished) {
                exportJob.thread.join();
                live.setFrozen(false);
                editUi.status = exportJob.message;
                std::fprintf(stderr, "%s\n", exportJob.message.c_str());
                if (exportJob.ok)
                    exported = exportPath;
            }
            // Regrown trees replace their old meshes between frames; the renderer never waits for them.
            if (live.update(glfwGetTime()) > 0 && selected)
                uploadInstances(grown, renderer, selected);

            // Overlays: the selected tree's volumes as wire frusta (the internal volume, Fig. 3's pink; the
            // edited one brighter) and a drawn volume's two lines as the user drew them (Fig. 3's yellow).
            std::vector<engine::LineVertex> lines;
            if (selected) {
                const scene::ExpandedTree& t = grown.trees[*selected];
                for (size_t v = 0; v < t.spec.volumes.size(); ++v)
                    appendFrustum(t.spec.volumes[v], t,
                                  int(v) == editUi.volume ? rgba(1, 0.5f, 0.8f, 1.0f) : rgba(0.9f, 0.35f, 0.6f, 0.7f), lines);
                if (std::optional<scene::Tree> doc = documentTree(live.document(), t.id))
                    for (const scene::Volume& v : doc->volumes)
                        if (const scene::Lines* l = std::get_if<scene::Lines>(&v.shape))
                            for (const auto* line : {&l->bottom, &l->top}) {
                                auto at = [&](const scene::Vec3& p) {
                                    return treeToWorld(t, glm::vec3(float(p[0]), float(p[1]), float(p[2])));
                                };
                                lines.push_back({at((*line)[0]), rgba(1, 0.95f, 0.2f, 1)});
                                lines.push_back({at((*line)[1]), rgba(1, 0.95f, 0.2f, 1)});
                            }
            }
            if (selected) {
                volumeTool.appendOverlay(grown, *selected, lines);
                if (!volumeTool.active())
                    handles.appendOverlay(grown, *selected, live, editUi, camera.camera(), lines);
                appendBudPoints(grown, *selected, lines);
            }
            renderer.setLines(frame.slot, lines);
            renderer.setOverlaysVisible(showUi);

            window.beginUi();
            if (showUi) {
                drawPanel(grown, window.device(), stats, frameMs, camera, selected);
                if (volumeTool.active()) {
                    ImGui::SetNextWindowPos(ImVec2(400, 60), ImGuiCond_Always);
                    ImGui::Begin("Tool", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoTitleBar);
                    ImGui::Text("%s (%s again to leave)", volumeTool.prompt(),
                                volumeTool.mode() == VolumeTool::Mode::Stacked ? "V" : "B");
                    ImGui::End();
                }
                ImGui::SetNextWindowPos(ImVec2(float(window.width()) - 330.0f, 10), ImGuiCond_FirstUseEver);
                ImGui::SetNextWindowSize(ImVec2(320, 0), ImGuiCond_FirstUseEver);
                ImGui::Begin("Reference photo");
                ImGui::InputText("file", reference.path, sizeof(reference.path));
                if (ImGui::Button("load"))
                    loadReference(reference.path);
                if (reference.loaded) {
                    ImGui::SameLine();
                    if (ImGui::Button("place behind the tree"))
                        placeReference();
                    ImGui::SameLine();
                    if (ImGui::Button("remove")) {
                        renderer.setBackdrop(nullptr, 0, 0);
                        reference.loaded = false;
                    }
                    bool moved = ImGui::SliderFloat("opacity", &reference.opacity, 0.0f, 1.0f);
                    moved |= ImGui::SliderFloat("scale", &reference.scale, 0.2f, 3.0f);
                    if (moved)
                        placeReference();
                }
                if (!reference.error.empty())
                    ImGui::TextWrapped("%s", reference.error.c_str());
                ImGui::End();
                if (exportJob.thread.joinable()) {
                    ImGui::SetNextWindowPos(ImVec2(400, 10), ImGuiCond_FirstUseEver);
                    ImGui::Begin("Export");
                    size_t total = std::max<size_t>(exportJob.total, 1);
                    ImGui::Text("%s", exportPath.c_str());
                    ImGui::ProgressBar(float(exportJob.done) / float(total));
                    ImGui::End();
                }
                if (selected)
                    drawEditPanel(live, grown, *selected, savePath, editUi);
            }
            stats = renderer.record(frame.cmd, frame.target, camera.camera(), frame.slot);
            std::vector<uint8_t> pixels;
            window.endFrame(frame, showUi, screenshot ? &pixels : nullptr);
            if (screenshot) {
                std::string file = screenshotDir + "/sylva-screenshot-" + std::to_string(++screenshots) + ".png";
                std::vector<uint8_t> png = engine::encodePng({int(window.width()), int(window.height()), pixels});
                scene::WriteResult written = scene::writeFileAtomic(
                    file, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()), {});
                std::fprintf(stderr, written.ok ? "screenshot: %s\n" : "screenshot failed: %s\n",
                             written.ok ? file.c_str() : written.error.c_str());
            }
            ++frames;
        }
        if (exportJob.thread.joinable())
            exportJob.thread.join(); // quitting mid-export: finish writing it, never leave half a file
        swaps = live.swaps();
        for (const glm::vec3& p : volumeTool.lastDrawn())
            lastDrawn.push_back({p.x, p.y, p.z});
    }
    validationErrors = engine::validationErrorCount();

    nlohmann::ordered_json out;
    const engine::Camera& c = camera.camera();
    out["camera"] = {{"position", {c.position.x, c.position.y, c.position.z}},
                     {"forward", {c.forward.x, c.forward.y, c.forward.z}},
                     {"yaw", camera.yaw()},
                     {"pitch", camera.pitch()}};
    out["frames"] = frames;
    out["selected"] = selected ? nlohmann::ordered_json(grown.trees[*selected].id) : nlohmann::ordered_json();
    out["regrown"] = swaps;
    out["drawn_volumes"] = drawnVolumes;
    out["last_drawn"] = lastDrawn; // world end points of the last drawn volume: bottom line, top line
    out["saved"] = saved.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(saved);
    out["exported"] = exported.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(exported);
    out["validation_errors"] = validationErrors;
    std::printf("%s\n", out.dump().c_str());
    if (windowOptions.device.validation && validationErrors > 0)
        return 1;
    return 0;
}

} // namespace sylva
