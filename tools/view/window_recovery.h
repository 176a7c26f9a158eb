// The window's autosave and recovery (README, "Recovery"): every committed edit the live forest reports
// goes into UnsavedEdits, and once a frame, when anything changed, the edits not yet in the scene file
// (a copy of their commands) are handed to the autosave thread, which writes them as a recovery file (growth/scene/recovery_file.h) in this window's
// slot (view/recovery_slot.h). A save of the scene file itself makes it the new base; a save elsewhere
// leaves the base, but a clean exit after it removes the file as one with nothing unsaved does. An exit
// with unsaved edits keeps the file: the next window on the scene offers them.
//
// Opening: what a crashed window left in the claimed slot is read and checked against the scene as it
// is now. When the scene file changed since, the edits are tried on a copy of the document: if every
// one still applies they are offered (with a note that the scene changed), else only discarding is.
#pragma once

#include "view/autosave.h"
#include "view/recovery_slot.h"

#include "growth/scene/recovery_file.h"
#include "growth/scene/unsaved_edits.h"

#include <memory>
#include <optional>
#include <string>

namespace sylva {

enum class RecoverMode { Ask, Yes, No }; // --recover: the window asks, replays, or discards

// A recovery file a crashed window left for this scene.
struct FoundRecovery {
    std::filesystem::path file;
    std::optional<scene::RecoveryFile> recovery; // unset when the file is damaged
    std::string problem;       // damaged, or an edit that no longer applies: only discarding is offered
    bool sceneChanged = false; // the scene file is not the one the edits started from
    // The question the window asks ("Restore 3 unsaved edits from ...?").
    std::string question() const;
};

class WindowRecovery {
public:
    // Claims a slot for `scenePath` and reads what it holds; `document` is the scene as loaded.
    WindowRecovery(const std::string& scenePath, const scene::Scene& document);

    // Where this window autosaves, or why it does not: for the window and stderr. Empty when it
    // autosaves to the scene's first slot.
    const std::string& notice() const { return notice_; }
    bool autosaving() const { return saver_ != nullptr; }
    const std::filesystem::path& file() const { return slot_.file(); }

    // A crashed window's edits, until restored or discarded.
    const std::optional<FoundRecovery>& found() const { return found_; }
    // Takes the found edits to replay (they come back through record() as they apply).
    std::optional<scene::Script> takeFound();
    void discardFound();

    // Every step the live forest reports.
    void record(const scene::ScriptStep& step);
    // After a successful save to `path`.
    void saved(const std::string& path);
    // Once a frame: writes the recovery file when the edits changed since the last write.
    void flush();
    // On exit: removes the file when nothing is unsaved; returns what stderr should say, if anything.
    std::string finish();

    // Autosave failures (empty while it works).
    std::string lastError() const { return saver_ ? saver_->lastError() : std::string(); }
    // What autosaving cost: files written (or removed), the longest the frame thread spent handing the
    // edits over, and the longest serialization and write on the autosave thread, in milliseconds.
    struct Cost {
        size_t writes = 0;
        double frameMs = 0, writeMs = 0;
    };
    Cost cost() const;

private:
    void readFound(const scene::Scene& document);

    RecoverySlot slot_;
    std::unique_ptr<Autosaver> saver_;
    std::string notice_;
    std::optional<FoundRecovery> found_;
    scene::UnsavedEdits edits_;
    scene::FileStamp base_;  // the scene file the edits start from
    bool dirty_ = false;     // edits changed since the last write
    bool onDisk_ = false;    // this window wrote a recovery file that is still there
    double frameMs_ = 0;   // the longest flush() that wrote
};

} // namespace sylva
