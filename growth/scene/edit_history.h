// Undo and redo over edit commands (docs/architecture.md, "Every edit is a command"). Holds each applied
// command with the Revert that undoes it; a command applied after undos drops the undone ones (the redo
// tail). Not thread-safe; the Document it is used with must change only through it while it holds entries.
#pragma once

#include "edit_command.h"

#include <string>
#include <vector>

namespace scene {

struct HistoryStep {
    bool ok = false;
    std::vector<uint32_t> touched; // trees to regrow (or drop)
    LoadError error;               // when !ok
    bool wholeScene = false;       // a scene-wide command (ApplyResult::wholeScene): compare expansions
};

class EditHistory {
public:
    // applyCommand(); on success records it and forgets what could be redone.
    ApplyResult apply(Scene& scene, const Command& command, const ApplyOptions& options = {});

    // Undoes the last applied (or redone) command; !ok ("nothing to undo") when there is none.
    HistoryStep undo(Scene& scene, const ApplyOptions& options = {});

    // Applies the last undone command again; !ok ("nothing to redo") when there is none.
    HistoryStep redo(Scene& scene, const ApplyOptions& options = {});

    size_t undoCount() const { return done_.size(); }
    size_t redoCount() const { return undone_.size(); }
    void clear();

private:
    struct Entry {
        Command command;
        Revert revert;
        std::vector<uint32_t> touched;
        bool wholeScene = false;
    };
    // Moves the last entry of `from` to the end of `to`: a successful step touching `touched`.
    static HistoryStep move(std::vector<Entry>& from, std::vector<Entry>& to, std::vector<uint32_t> touched,
                            bool wholeScene);

    std::vector<Entry> done_;
    std::vector<Entry> undone_; // the most recently undone last
};

} // namespace scene
