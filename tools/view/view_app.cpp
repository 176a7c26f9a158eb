#include "view/view_app.h"

#include "view/edit_panel.h"
#include "view/key_bindings.h"
#include "view/overlays.h"
#include "view/recovery_prompt.h"
#include "view/scene_panel.h"
#include "view/weather_panel.h"
#include "grown/render_scene.h"

#include "engine/textures/texture_gen.h"
#include "growth/scene/atomic_file.h"
#include "growth/scene/command_json.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <utility>

namespace sylva {

ViewApp::ViewApp(engine::Window& window, engine::Renderer& renderer, GrownScene& grown, const ViewOptions& options,
                 WindowRecovery& recovery)
    : window_(window), renderer_(renderer), grown_(grown), options_(options), live_(grown, &renderer),
      camera_(sceneCamera(grown, options.camera).value_or(engine::Camera{})), lighting_(lightLighting(grown.scene)),
      recovery_(recovery), showUi_(options.showUi), reference_(renderer)
{
    if (!options.commandLog.empty())
        log_.emplace();
    live_.setListener([this](const scene::ScriptStep& step) {
        if (log_)
            log_->record(step);
        recovery_.record(step);
    });
    live_.setRefusedListener([this](const std::string& message) { refused(message); });
    if (!recovery_.notice().empty()) {
        std::fprintf(stderr, "%s\n", recovery_.notice().c_str());
        toast_.show(recovery_.notice(), glfwGetTime(), 10);
    }
    if (recovery_.found() && options.recover == RecoverMode::Yes)
        restore();
    if (!options.reference.empty()) {
        reference_.load(options.reference);
        reference_.place(grown_, selected_, camera_.camera());
        showReference_ = true;
    }
    lastTime_ = glfwGetTime();
}

void ViewApp::run()
{
    while (!window_.shouldClose())
        frame();
    writeCommandLog();
    const std::string kept = recovery_.finish();
    if (!kept.empty())
        std::fprintf(stderr, "%s\n", kept.c_str());
}

ViewReport ViewApp::report() const
{
    ViewReport r;
    r.camera = camera_.camera();
    r.yaw = camera_.yaw();
    r.pitch = camera_.pitch();
    r.frames = frames_;
    r.readySeconds = readySeconds_;
    if (selected_)
        r.selectedId = grown_.trees[*selected_].id;
    r.regrown = live_.swaps();
    r.tools = toolReport_;
    r.saved = saved_;
    r.exported = exportJob_.exported();
    r.logged = log_ ? log_->script().steps.size() : 0;
    r.recovered = recovered_;
    r.refused = refused_;
    r.lastRefused = lastRefused_;
    r.recoveryFile = recovery_.autosaving() ? recovery_.file().string() : "";
    r.autosave = recovery_.cost();
    return r;
}

void ViewApp::frame()
{
    engine::Window::Frame frame;
    if (!window_.beginFrame(frame)) {
        glfwWaitEventsTimeout(0.05);
        return;
    }
    double now = glfwGetTime();
    float dt = std::min(float(now - lastTime_), 0.1f);
    frameMs_ = 0.9 * frameMs_ + 0.1 * 1000.0 * dt;
    lastTime_ = now;

    // While the window asks about a crashed window's edits, nothing else takes the keys or the pointer.
    // Esc still quits (the file is kept for the next window).
    const bool asking = askingRecovery();
    if (!asking) {
        handleKeys(dt);
        handlePointer();
    } else {
        keys_.sample(window_.handle());
        if (keys_.pressed(GLFW_KEY_ESCAPE))
            quit();
    }
    finishJobs();
    // Wind and sky follow the document (their commands), the wind's time the frame clock.
    animationTime_ += dt;
    engine::Lighting lighting = lighting_;
    applyWindAndSky(live_.document(), lighting);
    renderer_.setLighting(lighting); // re-renders shadows and impostors only when the sun changed
    renderer_.setTime(animationTime_);
    drawOverlays(frame.slot);
    window_.beginUi();
    if (showUi_)
        drawUi();
    if (asking)
        drawRecoveryQuestion();
    stats_ = renderer_.record(frame.cmd, frame.target, camera_.camera(), frame.slot);
    std::vector<uint8_t> pixels;
    const bool shot = screenshotRequested_;
    screenshotRequested_ = false;
    window_.endFrame(frame, showUi_ || asking, shot ? &pixels : nullptr);
    if (shot)
        saveScreenshot(pixels);
    recovery_.flush();
    tellAutosaveErrors();
    if (++frames_ == 1)
        reportReady();
}

// The first frame: every tree is at its final level of detail (the scene was grown, its levels built and
// its impostors captured before it), so the time to it finishing is the time to a finished picture.
void ViewApp::reportReady()
{
    window_.waitIdle();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - options_.started).count();
    readySeconds_ = seconds;
    std::fprintf(stderr, "ready in %.2f s: every tree at its final level of detail (growth %.2f s, levels and upload %.2f s, "
                         "window and first frame %.2f s)\n",
                 seconds, options_.growSeconds, options_.uploadSeconds,
                 seconds - options_.growSeconds - options_.uploadSeconds);
}

// Keys go through the table; held keys (flying) add to the frame's movement.
void ViewApp::handleKeys(float dt)
{
    keys_.sample(window_.handle());
    move_ = glm::vec3(0);
    if (!ImGui::GetIO().WantCaptureKeyboard)
        for (const KeyBinding& b : keyBindings()) {
            if (!b.run || b.modifiers != keys_.modifiers())
                continue;
            // A held key flies only when it went down alone: letting go of Ctrl before S is no flight.
            bool fire = b.trigger == Trigger::Hold ? keys_.held(b.key) && !keys_.chorded(b.key) : keys_.pressed(b.key);
            if (fire)
                b.run(*this);
        }
    camera_.fly(glm::clamp(move_, glm::vec3(-1), glm::vec3(1)), dt);
    // A tool request from the edit panel's buttons.
    if (editUi_.toolRequest != 0)
        toggleTool(editUi_.toolRequest == 1   ? Tool::DrawStacked
                   : editUi_.toolRequest == 2 ? Tool::DrawIndependent
                                              : Tool::Sketch);
    editUi_.toolRequest = 0;
    if (std::exchange(editUi_.saveRequest, false))
        save();
}

ToolContext ViewApp::toolContext()
{
    return ToolContext{grown_, live_, editUi_, selected_, toolReport_, showUi_};
}

// Window pixels for the position and the size alike (the sketch camera's pixels are these). The buttons
// are left to handlePointer: reading a sticky button twice a frame would lose a click.
PointerEvent ViewApp::pointerNow() const
{
    GLFWwindow* w = window_.handle();
    glm::dvec2 cursor;
    glfwGetCursorPos(w, &cursor.x, &cursor.y);
    int winW = 0, winH = 0;
    glfwGetWindowSize(w, &winW, &winH);
    PointerEvent e;
    e.position = glm::vec2(cursor);
    e.windowSize = glm::vec2(float(std::max(winW, 1)), float(std::max(winH, 1)));
    e.modifiers = keys_.modifiers();
    e.time = glfwGetTime();
    e.camera = camera_.camera();
    e.ray = viewRay(e.camera, e.position, e.windowSize);
    return e;
}

void ViewApp::handlePointer()
{
    PointerEvent e = pointerNow();
    GLFWwindow* w = window_.handle();
    e.leftDown = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    e.rightDown = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    e.delta = e.position - glm::vec2(lastCursor_);
    e.leftPressed = e.leftDown && !leftWasDown_;
    e.leftReleased = !e.leftDown && leftWasDown_;
    lastCursor_ = glm::dvec2(e.position);
    leftWasDown_ = e.leftDown;

    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureMouse)
        return;
    if (e.rightDown)
        camera_.look(e.delta.x, e.delta.y);
    if (io.MouseWheel != 0)
        camera_.changeSpeed(io.MouseWheel);
    InteractionTool& active = tool(activeTool_);
    if (active.needsSelection() && !selected_)
        return;
    const std::optional<uint32_t> before = selected_;
    ToolContext context = toolContext();
    active.pointer(e, context);
    if (selected_ != before)
        live_.setHighlight(selected_);
}

void ViewApp::finishJobs()
{
    if (std::optional<std::string> message = exportJob_.poll(live_)) {
        editUi_.status = *message;
        std::fprintf(stderr, "%s\n", message->c_str());
    }
    // Regrown trees replace their old meshes between frames; the renderer never waits for them.
    live_.setViewpoint(camera_.camera().position);
    live_.update(glfwGetTime());
}

void ViewApp::drawOverlays(uint32_t slot)
{
    std::vector<engine::LineVertex> lines;
    if (selected_)
        appendTreeOverlay(grown_, *selected_, editUi_.volume, lines);
    // Tools that work on the selection draw nothing without one; the sketch tool draws its tree.
    ToolContext context = toolContext();
    tool(activeTool_).appendOverlay(context, camera_.camera(), lines);
    renderer_.setLines(slot, lines);
    renderer_.setSeason(sceneSeason(grown_.scene)); // a setSeason edit, its undo, a load; nothing when unchanged
    renderer_.setOverlaysVisible(showUi_);
}

void ViewApp::drawUi()
{
    drawScenePanel({grown_, window_.device(), stats_, frameMs_, camera_, selected_, &showHelp_, &showReference_,
                    &editUi_.toolRequest, [&](double season) {
                        applyFromWidget(live_, scene::SetSeason{season}, editUi_, "season");
                    }});
    InteractionTool& active = tool(activeTool_);
    if (*active.prompt()) {
        ImGui::SetNextWindowPos(ImVec2(400, 60), ImGuiCond_Always);
        ImGui::Begin("Tool", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoTitleBar);
        ImGui::Text("%s: %s (its key again to leave)", active.name(), active.prompt());
        ImGui::End();
    }
    if (showReference_)
        reference_.drawPanel(&showReference_, grown_, selected_, camera_.camera());
    if (showHelp_)
        drawKeyHelp(&showHelp_);
    exportJob_.drawProgress();
    if (activeTool_ == Tool::Sketch) {
        const std::optional<uint32_t> before = selected_;
        ToolContext context = toolContext();
        sketchTool_.drawPanel(context);
        if (selected_ != before)
            live_.setHighlight(selected_);
    } else if (activeTool_ == Tool::Ecosystem) {
        drawEcosystemPanel();
    } else if (selected_) {
        drawEditPanel(live_, grown_, *selected_, editUi_);
    }
    toast_.draw(glfwGetTime());
}

void ViewApp::drawEcosystemPanel()
{
    const std::optional<uint32_t> before = selected_;
    ImGui::SetNextWindowPos(ImVec2(10, 300), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(430, 560), ImGuiCond_FirstUseEver);
    ImGui::Begin("Ecosystem");
    ImGui::TextDisabled("%zu jobs pending, %llu trees regrown", live_.pending(), (unsigned long long)live_.swaps());
    if (ImGui::CollapsingHeader("species", ImGuiTreeNodeFlags_DefaultOpen)) {
        std::optional<uint32_t> selectedId;
        if (selected_ && *selected_ < grown_.trees.size())
            selectedId = grown_.trees[*selected_].id;
        drawSpeciesPanel(live_, grown_, selectedId, speciesUi_, editUi_);
        ecosystemTool_.settings().species = speciesUi_.chosen;
    }
    if (ImGui::CollapsingHeader("brush", ImGuiTreeNodeFlags_DefaultOpen)) {
        ToolContext context = toolContext();
        ecosystemTool_.drawPanel(context);
    }
    if (ImGui::CollapsingHeader("terrain")) { // closed at first: the window test clicks the brush section
        ToolContext context = toolContext();
        ecosystemTool_.drawTerrainPanel(context);
    }
    if (ImGui::CollapsingHeader("wind and sky"))
        drawWeatherPanel(live_, editUi_);
    if (!editUi_.status.empty())
        ImGui::TextWrapped("%s", editUi_.status.c_str());
    ImGui::End();
    if (selected_ != before)
        live_.setHighlight(selected_);
}

InteractionTool& ViewApp::tool(Tool which)
{
    switch (which) {
    case Tool::DrawStacked: return stackedTool_;
    case Tool::DrawIndependent: return independentTool_;
    case Tool::Sketch: return sketchTool_;
    case Tool::Ecosystem: return ecosystemTool_;
    case Tool::Select: break;
    }
    return selectTool_;
}

void ViewApp::toggleTool(Tool which)
{
    Tool next = activeTool_ == which ? Tool::Select : which;
    if (tool(next).needsSelection() && !selected_)
        return;
    tool(activeTool_).reset();
    activeTool_ = next;
    tool(activeTool_).reset();
}

void ViewApp::frameSelection()
{
    if (selected_)
        camera_.frame(treeBounds(grown_, *selected_));
}

void ViewApp::toggleShadows()
{
    lighting_.shadows = !lighting_.shadows;
    renderer_.setLighting(lighting_);
}

void ViewApp::save()
{
    std::string error = live_.save(options_.savePath);
    editUi_.status = error.empty() ? "saved " + options_.savePath : error;
    if (error.empty()) {
        saved_ = options_.savePath;
        recovery_.saved(options_.savePath);
    } else {
        std::fprintf(stderr, "save failed: %s\n", error.c_str());
    }
    writeCommandLog();
}

void ViewApp::drawRecoveryQuestion()
{
    const RecoveryAnswer answer = drawRecoveryPrompt(*recovery_.found());
    if (answer == RecoveryAnswer::Restore) {
        restore();
    } else if (answer == RecoveryAnswer::Discard) {
        std::fprintf(stderr, "discarded the recovery file %s\n", recovery_.found()->file.string().c_str());
        recovery_.discardFound();
    }
}

// Each step goes through the live forest as the window's own edits do: it regrows, it is logged and
// autosaved, and undo and redo work on it.
void ViewApp::restore()
{
    const std::string file = recovery_.found()->file.string();
    std::optional<scene::Script> script = recovery_.takeFound();
    if (!script)
        return;
    size_t applied = 0;
    for (const scene::ScriptStep& step : script->steps) {
        const std::string error = step.kind == scene::ScriptStep::Kind::Apply  ? live_.apply(step.command)
                                  : step.kind == scene::ScriptStep::Kind::Undo ? live_.undo()
                                                                              : live_.redo();
        if (!error.empty())
            break;
        ++applied;
    }
    recovered_ += applied;
    const std::string message = "restored " + std::to_string(applied) + " of " + std::to_string(script->steps.size()) +
                                " recovered steps from " + file;
    std::fprintf(stderr, "%s\n", message.c_str());
    toast_.show(message, glfwGetTime());
}

void ViewApp::refused(const std::string& message)
{
    ++refused_;
    lastRefused_ = message;
    std::fprintf(stderr, "edit refused: %s\n", message.c_str());
    toast_.show("edit refused: " + message, glfwGetTime());
}

void ViewApp::tellAutosaveErrors()
{
    std::string error = recovery_.lastError();
    if (error == autosaveError_)
        return;
    autosaveError_ = error;
    if (error.empty())
        return;
    std::fprintf(stderr, "%s\n", error.c_str());
    toast_.show(error, glfwGetTime(), 8);
}

void ViewApp::growSuggestions()
{
    if (activeTool_ != Tool::Sketch || ImGui::GetIO().WantCaptureMouse)
        return;
    ToolContext context = toolContext();
    sketchTool_.suggest(pointerNow(), context);
}

void ViewApp::writeCommandLog()
{
    if (!log_)
        return;
    scene::WriteResult w = scene::writeFileAtomic(options_.commandLog, scene::serializeScript(log_->script()));
    if (!w.ok)
        std::fprintf(stderr, "command log %s: %s\n", options_.commandLog.c_str(), w.error.c_str());
}

void ViewApp::editVolume(int key)
{
    if (selected_)
        applyKeyEdit(live_, grown_, *selected_, key, editUi_);
}

void ViewApp::saveScreenshot(const std::vector<uint8_t>& pixels)
{
    std::string file = options_.screenshotDir + "/sylva-screenshot-" + std::to_string(++screenshots_) + ".png";
    std::vector<uint8_t> png = engine::encodePng({int(window_.width()), int(window_.height()), pixels});
    scene::WriteResult written =
        scene::writeFileAtomic(file, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()), {});
    std::fprintf(stderr, written.ok ? "screenshot: %s\n" : "screenshot failed: %s\n",
                 written.ok ? file.c_str() : written.error.c_str());
}

} // namespace sylva
