// The edits a window made since its scene file was last written, kept as commands (not Document
// copies) so that they can be written out as a sylva-script that rebuilds the same history: the
// window's recovery file (recovery_file.h). It follows the steps the edit history reports
// (LiveForest's listener: apply, undo, redo) with the same done / undone stacks as EditHistory.
//
// Two marks: the base (the commands already in the scene file: reset when the scene file itself is
// saved) and the save (reset by any save, wherever it went: "nothing unsaved" for a clean exit). The
// script replays, on the base document with an empty history, the commands in effect above the base
// and then the undone ones (applied and undone again), so the replayed window can undo and redo as the
// crashed one could. A document below the base (undone past the last save of the scene file, or
// changed there) cannot be written as commands on the saved file: script() is empty then.
#pragma once

#include "command_json.h"

#include <optional>
#include <vector>

namespace scene {

class UnsavedEdits {
public:
    void record(const ScriptStep& step);
    // The scene file now holds the document: it is the new base (and saved).
    void baseSaved() { base_ = save_ = here(); }
    // The document was written elsewhere: nothing is unsaved, the base stays.
    void savedElsewhere() { save_ = here(); }

    // Commands in effect above the base; 0 when the document is the base's (or below it).
    size_t editsAboveBase() const;
    // Whether the document differs from what was last saved.
    bool unsaved() const { return !at(save_); }
    // The steps that rebuild the history above the base; nullopt when the document is below it.
    std::optional<Script> script() const;

private:
    // A point in the history: `depth` commands in effect. `left` once a command was applied below it
    // (the commands under it are no longer those it marked).
    struct Mark {
        size_t depth = 0;
        bool left = false;
    };
    Mark here() const { return {done_.size(), false}; }
    bool at(const Mark& m) const { return !m.left && done_.size() == m.depth; }
    bool above(const Mark& m) const { return !m.left && done_.size() >= m.depth; }

    std::vector<Command> done_;
    std::vector<Command> undone_; // the next to redo last
    Mark base_, save_;
};

} // namespace scene
