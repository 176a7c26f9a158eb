#include "edit_history.h"

namespace scene {

ApplyResult EditHistory::apply(Scene& scene, const Command& command, const ApplyOptions& options)
{
    ApplyResult r = applyCommand(scene, command, options);
    if (r.ok) {
        done_.push_back({command, r.revert, r.touched, r.wholeScene});
        undone_.clear();
    }
    return r;
}

HistoryStep EditHistory::undo(Scene& scene, const ApplyOptions& options)
{
    if (done_.empty())
        return {false, {}, {options.file, options.pointer, "nothing to undo"}};
    revert(scene, done_.back().revert);
    return move(done_, undone_, done_.back().touched, done_.back().wholeScene);
}

HistoryStep EditHistory::redo(Scene& scene, const ApplyOptions& options)
{
    if (undone_.empty())
        return {false, {}, {options.file, options.pointer, "nothing to redo"}};
    // The Document is back where the command first applied, so it applies the same way again.
    ApplyResult r = applyCommand(scene, undone_.back().command, options);
    if (!r.ok)
        return {false, {}, r.error};
    undone_.back().revert = std::move(r.revert);
    return move(undone_, done_, r.touched, r.wholeScene);
}

HistoryStep EditHistory::move(std::vector<Entry>& from, std::vector<Entry>& to, std::vector<uint32_t> touched,
                              bool wholeScene)
{
    to.push_back(std::move(from.back()));
    from.pop_back();
    return {true, std::move(touched), {}, wholeScene};
}

void EditHistory::clear()
{
    done_.clear();
    undone_.clear();
}

} // namespace scene
