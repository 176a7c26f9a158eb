// The living forest (docs/forest.md, "Live regrowth in the window"): the window's document, its edit
// history, and the background regrowth of edited trees. A tree added live is grown the same way and
// joins the end of grown.trees when done; a deleted one is hidden (scale 0) and keeps its slot. Edits go through scene commands; each touched tree gets a new
// version and a regrowth job on a worker thread; a queued job is superseded by a newer one for the
// same tree; a finished result is swapped in when it is newer than what is shown (ours: dropping
// everything older than the current version would show nothing while edits arrive every
// frame) and dropped otherwise; the frame loop swaps between frames and never waits for a job.
#pragma once

#include "grown/grown_scene.h"

#include "engine/renderer.h"
#include "growth/scene/command_json.h"
#include "growth/scene/edit_command.h"
#include "growth/scene/edit_history.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace sylva {

class LiveForest {
public:
    // Takes the grown scene; `renderer` already shows it (uploadScene).
    LiveForest(GrownScene& grown, engine::Renderer& renderer);
    ~LiveForest(); // stops the worker, dropping unfinished jobs

    // Applies a command through the history; on success schedules regrowth of the touched trees.
    // `replaceLast` replaces the previous command when it came from the same continuous gesture (a
    // slider drag), so one drag is one undo step. Returns the error text, empty on success.
    std::string apply(const scene::Command& command, bool replaceLast = false);
    std::string undo();
    std::string redo();

    // Called after every successful change of the document, with the step as an edit script gives it
    // (a replaced command is an undo and then the new command), so `sylva replay` of the steps gives
    // the same document: the window's --command-log.
    using StepListener = std::function<void(const scene::ScriptStep&)>;
    void setListener(StepListener listener) { listener_ = std::move(listener); }
    bool canUndo() const { return history_.undoCount() > 0; }
    bool canRedo() const { return history_.redoCount() > 0; }

    // Call once per frame before recording: swaps finished regrowth into the renderer, and refreshes
    // shadows and impostors once edits have settled for `settleSeconds`. Returns the trees swapped in.
    int update(double now, double settleSeconds = 0.5);

    // Saves the document atomically to `path` (the file it was loaded from by default).
    std::string save(const std::string& path);

    // Trees with a regrowth job queued or running.
    size_t pending() const;
    uint64_t swaps() const { return swaps_; }
    // While frozen (an export reads the grown scene on another thread) edits are refused and finished
    // regrowth waits; unfreezing swaps it in.
    void setFrozen(bool frozen) { frozen_ = frozen; }
    bool frozen() const { return frozen_; }
    // Tests: every regrowth job sleeps this long first (an artificially slow job).
    void setJobDelayForTesting(double seconds) { jobDelay_ = seconds; }
    const scene::Scene& document() const { return grown_.scene; }
    // The index in grown.trees of tree `id`, if any.
    std::optional<size_t> indexOf(uint32_t id) const;

private:
    using Clock = std::chrono::steady_clock;
    struct Job {
        uint32_t id;
        uint64_t version;
        uint32_t growFrom = UINT32_MAX; // an animation frame: sketch branches from this id part grown
        float growFraction = 1;
        Clock::time_point showAt{};     // not swapped in before this
    };
    struct Done {
        uint32_t id;
        uint64_t version;
        scene::ExpandedTree tree;
        growth::TreeResult result;
        engine::SimplifiedBark bark;
        double seconds;
        Clock::time_point showAt{};
    };

    std::string step(bool back); // undo (back) or redo
    bool join(Done& done);        // a tree added live joins grown.trees (at the end); false if superseded
    void schedule(const std::vector<uint32_t>& ids);
    // Regrows tree `id` as schedule() does, after animation frames in which its branches from id
    // `growFrom` on grow in (a prediction or propagation of a sketched tree).
    void scheduleGrowIn(uint32_t id, uint32_t growFrom);
    // The next id of tree `id`'s sketch, if it is a sketched tree of the document.
    std::optional<uint32_t> sketchNextId(uint32_t id) const;
    void work();

    GrownScene& grown_;
    engine::Renderer& renderer_;
    scene::EditHistory history_;
    bool lastReplaceable_ = false;
    StepListener listener_;
    void notify(scene::ScriptStep::Kind kind, const scene::Command* command = nullptr);

    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<Job> queue_;
    std::vector<Done> done_;
    std::vector<uint64_t> versions_; // per grown.trees index: the newest version requested
    std::vector<uint64_t> shown_;    // per grown.trees index: the version on screen
    std::map<uint32_t, uint64_t> newVersions_; // trees added live, not grown yet: the newest version
    bool hidden_ = false;            // a tree was hidden (deleted): upload again
    scene::Scene snapshot_;          // the document the worker expands from (copied under the mutex)
    size_t running_ = 0;
    bool stop_ = false;
    std::thread worker_;

    std::atomic<double> jobDelay_{0};
    bool frozen_ = false;
    double lastSwap_ = -1;
    uint64_t swaps_ = 0;
};

} // namespace sylva
