#include "edit_history.h"

namespace scene {

ApplyResult EditHistory::apply(Scene& scene, const Command& command, const ApplyOptions& options)
{
    ApplyResult r = applyCommand(scene, command, options);
    if (r.ok) {
        done_.push_back({command, r.revert, r.touched});
        undone_.clear();
    }
    return r;
}

HistoryStep EditHistory::undo(Scene& scene, const ApplyOptions& options)
{
    HistoryStep step;
    if (done_.empty()) {
        step.error = {options.file, options.pointer, "nothing to undo"};
        return step;
    }
    Entry e = std::move(done_.back());
    done_.pop_back();
    revert(scene, e.revert);
    step.ok = true;
    step.touched = e.touched;
    undone_.push_back(std::move(e));
    return step;
}

HistoryStep EditHistory::redo(Scene& scene, const ApplyOptions& options)
{
    HistoryStep step;
    if (undone_.empty()) {
        step.error = {options.file, options.pointer, "nothing to redo"};
        return step;
    }
    // The Document is back where the command first applied, so it applies the same way again.
    ApplyResult r = applyCommand(scene, undone_.back().command, options);
    if (!r.ok) {
        step.error = r.error;
        return step;
    }
    Entry e = std::move(undone_.back());
    undone_.pop_back();
    e.revert = std::move(r.revert);
    step.ok = true;
    step.touched = r.touched;
    done_.push_back(std::move(e));
    return step;
}

void EditHistory::clear()
{
    done_.clear();
    undone_.clear();
}

} // namespace scene
