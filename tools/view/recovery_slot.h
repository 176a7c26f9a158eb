// Where a window keeps its recovery file (README, "Recovery"): $XDG_STATE_HOME/sylva (default
// ~/.local/state/sylva), one file per scene, named for the scene's file name and a hash of its absolute
// path, so a read-only scene folder or a source checkout never gets files beside the scene.
//
// A window owns its file through an flock on a lock file beside it, held until the window exits; the
// kernel releases it when the process dies, however it dies. A second window on the same scene finds
// the first slot locked and takes the next ("NAME-HASH-2.recovery.json", up to kSlots), so it never
// writes the first one's file. A window reopened after a crash takes the first unlocked slot that holds
// a recovery file (the crashed window's), else the first unlocked one. Lock files stay (a few bytes):
// removing one another process may be about to lock would let two windows share a slot.
#pragma once

#include <filesystem>
#include <string>

namespace sylva {

class RecoverySlot {
public:
    static constexpr int kSlots = 8;

    // Claims a slot for the scene file at `scene`; !held() (with problem()) when none could be.
    explicit RecoverySlot(const std::filesystem::path& scene);
    ~RecoverySlot();
    RecoverySlot(const RecoverySlot&) = delete;
    RecoverySlot& operator=(const RecoverySlot&) = delete;

    bool held() const { return fd_ >= 0; }
    const std::string& problem() const { return problem_; } // why no slot is held
    const std::filesystem::path& file() const { return file_; } // the recovery file (may not exist)
    int index() const { return index_; }                        // 0 for the first slot
    const std::filesystem::path& scene() const { return scene_; } // absolute

    // The folder recovery files go in.
    static std::filesystem::path folder();

private:
    std::filesystem::path scene_, file_;
    int fd_ = -1;
    int index_ = -1;
    std::string problem_;
};

} // namespace sylva
