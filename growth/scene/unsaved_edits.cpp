#include "unsaved_edits.h"

namespace scene {

void UnsavedEdits::record(const ScriptStep& step)
{
    switch (step.kind) {
    case ScriptStep::Kind::Apply:
        for (Mark* m : {&base_, &save_})
            m->left = m->left || done_.size() < m->depth;
        done_.push_back(step.command);
        undone_.clear();
        break;
    case ScriptStep::Kind::Undo:
        if (!done_.empty()) {
            undone_.push_back(std::move(done_.back()));
            done_.pop_back();
        }
        break;
    case ScriptStep::Kind::Redo:
        if (!undone_.empty()) {
            done_.push_back(std::move(undone_.back()));
            undone_.pop_back();
        }
        break;
    }
}

size_t UnsavedEdits::editsAboveBase() const { return above(base_) ? done_.size() - base_.depth : 0; }

std::optional<Script> UnsavedEdits::script() const
{
    if (!above(base_))
        return std::nullopt;
    Script script;
    auto apply = [&](const Command& c) { script.steps.push_back({ScriptStep::Kind::Apply, c, {}}); };
    for (size_t i = base_.depth; i < done_.size(); ++i)
        apply(done_[i]);
    // The redo stack: applied in the order they were first done, then undone back to here.
    for (auto it = undone_.rbegin(); it != undone_.rend(); ++it)
        apply(*it);
    for (size_t i = 0; i < undone_.size(); ++i)
        script.steps.push_back({ScriptStep::Kind::Undo, {}, {}});
    for (size_t i = 0; i < script.steps.size(); ++i)
        script.steps[i].pointer = "/commands/" + std::to_string(i);
    return script;
}

} // namespace scene
