#include "view/window_recovery.h"

#include "growth/scene/edit_history.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <system_error>

namespace sylva {

namespace {

bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b)
{
    std::error_code ec;
    return std::filesystem::weakly_canonical(std::filesystem::absolute(a, ec), ec) == b;
}

// Tries the steps on a copy of the document; the first one refused, as "edit K: reason".
std::string firstRefused(const scene::Scene& document, const scene::Script& script)
{
    scene::Scene copy = document;
    scene::EditHistory history;
    for (size_t i = 0; i < script.steps.size(); ++i) {
        const scene::ScriptStep& s = script.steps[i];
        std::string reason;
        if (s.kind == scene::ScriptStep::Kind::Apply) {
            scene::ApplyResult r = history.apply(copy, s.command);
            reason = r.ok ? "" : r.error.pointer + ": " + r.error.reason;
        } else {
            scene::HistoryStep h = s.kind == scene::ScriptStep::Kind::Undo ? history.undo(copy) : history.redo(copy);
            reason = h.ok ? "" : h.error.reason;
        }
        if (!reason.empty())
            return "edit " + std::to_string(i + 1) + " no longer applies (" + reason + ")";
    }
    return {};
}

} // namespace

std::string FoundRecovery::question() const
{
    if (!problem.empty())
        return "A recovery file for this scene cannot be restored: " + problem + ".\n" + file.string();
    const scene::RecoveryFile& r = *recovery;
    std::string q = "Restore " + std::to_string(r.edits) + " unsaved edit" + (r.edits == 1 ? "" : "s") + " from " +
                    r.written + "?";
    if (sceneChanged)
        q += "\nThe scene file changed since; every edit still applies to it.";
    return q;
}

WindowRecovery::WindowRecovery(const std::string& scenePath, const scene::Scene& document) : slot_(scenePath)
{
    base_ = scene::stampFile(slot_.scene()).value_or(scene::FileStamp{});
    if (!slot_.held()) {
        notice_ = "no autosave: " + slot_.problem();
        return;
    }
    saver_ = std::make_unique<Autosaver>(slot_.file());
    if (slot_.index() > 0)
        notice_ = "another window has this scene open: this one autosaves to " + slot_.file().string();
    std::error_code ec;
    if (std::filesystem::exists(slot_.file(), ec))
        readFound(document);
}

void WindowRecovery::readFound(const scene::Scene& document)
{
    FoundRecovery f;
    f.file = slot_.file();
    scene::RecoveryLoadResult loaded = scene::loadRecovery(f.file, document);
    if (!loaded.errors.empty()) {
        f.problem = "it is damaged (" + scene::formatError(loaded.errors[0]) + ")";
    } else if (loaded.recovery->scene != slot_.scene().string()) {
        f.problem = "it was written for " + loaded.recovery->scene;
    } else {
        f.sceneChanged = scene::FileStamp{loaded.recovery->sceneBytes, loaded.recovery->sceneHash} != base_;
        if (f.sceneChanged)
            f.problem = firstRefused(document, loaded.recovery->script);
        if (!f.problem.empty())
            f.problem = "the scene file changed since it was written (" + loaded.recovery->written + ") and " +
                        f.problem;
        f.recovery = std::move(loaded.recovery);
    }
    found_ = std::move(f);
}

std::optional<scene::Script> WindowRecovery::takeFound()
{
    if (!found_ || !found_->problem.empty())
        return std::nullopt;
    scene::Script script = std::move(found_->recovery->script);
    found_.reset();
    onDisk_ = true; // replaced by the next write, or removed
    dirty_ = true;
    return script;
}

void WindowRecovery::discardFound()
{
    if (!found_)
        return;
    found_.reset();
    saver_->remove();
    saver_->flush();
}

void WindowRecovery::record(const scene::ScriptStep& step)
{
    edits_.record(step);
    dirty_ = true;
}

void WindowRecovery::saved(const std::string& path)
{
    if (sameFile(path, slot_.scene())) {
        base_ = scene::stampFile(slot_.scene()).value_or(scene::FileStamp{});
        edits_.baseSaved();
    } else {
        edits_.savedElsewhere();
    }
    dirty_ = true;
}

// Nothing is written while a found file waits for its answer: it is still the crashed window's.
void WindowRecovery::flush()
{
    if (!dirty_ || !saver_ || found_)
        return;
    dirty_ = false;
    std::optional<scene::Script> script = edits_.script();
    if (!script || edits_.editsAboveBase() == 0) {
        if (onDisk_)
            saver_->remove();
        onDisk_ = false;
        return;
    }
    const auto start = std::chrono::steady_clock::now();
    auto r = std::make_shared<scene::RecoveryFile>(scene::RecoveryFile{slot_.scene().string(), base_.bytes, base_.hash,
                                                                       scene::utcNow(), edits_.editsAboveBase(),
                                                                       std::move(*script)});
    saver_->write([r] { return scene::serializeRecovery(*r); });
    const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - start;
    frameMs_ = std::max(frameMs_, took.count());
    onDisk_ = true;
}

WindowRecovery::Cost WindowRecovery::cost() const
{
    return saver_ ? Cost{saver_->written(), frameMs_, saver_->longestMs()} : Cost{};
}

std::string WindowRecovery::finish()
{
    if (!saver_)
        return {};
    if (found_) {
        saver_->flush();
        return "the recovery file " + found_->file.string() + " is kept (not restored, not discarded)";
    }
    flush();
    std::string message;
    if (!edits_.unsaved()) {
        if (onDisk_)
            saver_->remove();
        onDisk_ = false;
    } else if (onDisk_) {
        message = "unsaved edits kept in " + slot_.file().string() + ": reopen the scene to restore them";
    } else {
        message = "unsaved undos past the last save are not kept";
    }
    saver_->flush();
    return message;
}

} // namespace sylva
