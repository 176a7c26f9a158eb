// The window application behind `sylva view`: one object owns the window's state (camera, selection,
// the live forest, the interaction tools, panels, background jobs) and runs the frame loop. Keys reach
// it through the key table (view/key_bindings.h) as the actions below; the pointer goes to the active
// InteractionTool. With --command-log, every step the live forest reports (LiveForest::setListener) goes
// into a CommandLog (view/interaction_tool.h), written as a sylva-script on exit and on Ctrl+S; every
// step also goes to the window's autosave (view/window_recovery.h), and a refused change is shown for a
// few seconds at the bottom of the view and printed to stderr ("edit refused: ...").
#pragma once

#include "view/camera.h"
#include "view/ecosystem_tool.h"
#include "view/edit_panel.h"
#include "view/export_job.h"
#include "view/interaction_tool.h"
#include "view/keyboard.h"
#include "view/reference_photo.h"
#include "view/select_tool.h"
#include "view/sketch_tool.h"
#include "view/species_panel.h"
#include "view/status_toast.h"
#include "view/volume_tool.h"
#include "view/window_recovery.h"

#include "grown/live_forest.h"

#include "engine/renderer.h"
#include "engine/window/window.h"

#include <glm/vec3.hpp>

#include <chrono>
#include <optional>
#include <string>

namespace sylva {

struct ViewOptions {
    std::string scene;          // the scene file
    std::string camera;         // a camera of the scene, empty for its first
    std::string savePath;       // where Ctrl+S saves
    std::string exportPath;     // where X exports
    std::string screenshotDir;  // where P saves
    std::string reference;      // a reference photo to load, empty for none
    std::string commandLog;     // where the command log is written (on exit and Ctrl+S), empty for none
    bool showUi = true;
    RecoverMode recover = RecoverMode::Ask; // what to do with a crashed window's edits (--recover)
    // When `sylva view` started, and how long growing and uploading the scene took: the first frame
    // prints the time to a picture with every tree at its final level of detail.
    std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
    double growSeconds = 0, uploadSeconds = 0;
};

// What the session did, printed as JSON on exit (tests read it).
struct ViewReport {
    engine::Camera camera;
    float yaw = 0, pitch = 0;
    int frames = 0;
    double readySeconds = 0; // from the start of `sylva view` to the first frame finished, every tree at its final level
    std::optional<uint32_t> selectedId;
    uint64_t regrown = 0;
    ToolReport tools;
    std::string saved, exported; // empty when nothing was
    size_t logged = 0;           // steps in the command log
    size_t recovered = 0;        // steps of a crashed window's edits replayed
    int refused = 0;             // changes the document (or the history) refused
    std::string lastRefused;     // the last one's message
    std::string recoveryFile;    // where this window autosaved, empty without autosave
    WindowRecovery::Cost autosave;
};

class ViewApp {
public:
    enum class Tool { Select, DrawStacked, DrawIndependent, Sketch, Ecosystem };

    // `grown` is the grown scene, which the renderer already shows (uploadScene).
    // `recovery` is the scene's autosave slot, claimed before the window opened.
    ViewApp(engine::Window& window, engine::Renderer& renderer, GrownScene& grown, const ViewOptions& options,
            WindowRecovery& recovery);

    // Runs frames until the window closes.
    void run();
    ViewReport report() const;

    // The actions the key table binds.
    void fly(glm::vec3 direction) { move_ += direction; }
    void toggleUi() { showUi_ = !showUi_; }
    void toggleHelp() { showHelp_ = !showHelp_; }
    void toggleReferencePanel() { showReference_ = !showReference_; }
    void frameSelection();
    void quit() { window_.requestClose(); }
    void screenshot() { screenshotRequested_ = true; }
    void toggleTool(Tool tool);
    void toggleShadows();
    void exportForest() { exportJob_.start(live_, grown_, options_.exportPath); }
    void undo() { editUi_.status = live_.undo(); }
    void redo() { editUi_.status = live_.redo(); }
    void save();
    // G: the sketch tool's double-click action at the pointer (for pens).
    void growSuggestions();
    // A keyboard edit of the selected volume (a GLFW key: [ ] , . Tab; see applyKeyEdit).
    void editVolume(int key);

private:
    void frame();
    void handleKeys(float dt);
    void handlePointer();
    // The pointer as it is now; the buttons and the motion are left to handlePointer.
    PointerEvent pointerNow() const;
    void finishJobs();
    void drawOverlays(uint32_t slot);
    void drawUi();
    void drawEcosystemPanel();
    void saveScreenshot(const std::vector<uint8_t>& pixels);
    InteractionTool& tool(Tool which);
    ToolContext toolContext();
    void writeCommandLog();
    // A crashed window's edits: the question, and replaying them as if made here.
    bool askingRecovery() const { return recovery_.found() && options_.recover == RecoverMode::Ask; }
    void drawRecoveryQuestion();
    void restore();
    void refused(const std::string& message);
    void tellAutosaveErrors();
    void reportReady();

    engine::Window& window_;
    engine::Renderer& renderer_;
    GrownScene& grown_;
    const ViewOptions& options_;
    LiveForest live_;
    FlyCamera camera_;
    engine::Lighting lighting_;

    EditUiState editUi_;
    std::optional<uint32_t> selected_;
    SelectTool selectTool_;
    VolumeTool stackedTool_{VolumeTool::Mode::Stacked};
    VolumeTool independentTool_{VolumeTool::Mode::Independent};
    SketchTool sketchTool_;
    EcosystemTool ecosystemTool_;
    SpeciesUiState speciesUi_;
    Tool activeTool_ = Tool::Select;
    ToolReport toolReport_;
    std::optional<CommandLog> log_; // with --command-log
    WindowRecovery& recovery_;
    StatusToast toast_;
    size_t recovered_ = 0;
    int refused_ = 0;
    std::string lastRefused_, autosaveError_;

    Keyboard keys_;
    glm::vec3 move_{0};
    glm::dvec2 lastCursor_{0};
    bool leftWasDown_ = false;
    bool showUi_ = true, showHelp_ = false, showReference_ = false;

    ReferencePhoto reference_;
    ExportJob exportJob_;
    std::string saved_;
    bool screenshotRequested_ = false;
    int screenshots_ = 0;
    int frames_ = 0;
    double readySeconds_ = 0; // ViewReport::readySeconds
    double lastTime_ = 0, frameMs_ = 0;
    double animationTime_ = 0; // the wind's clock: the sum of frame times
    engine::FrameStats stats_;
};

} // namespace sylva
