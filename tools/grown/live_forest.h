// The living forest (docs/forest.md, "Live regrowth in the window"): the window's document, its edit
// history, and the background regrowth of what an edit changed, as oneTBB tasks.
//
// A tree-level edit regrows the trees it touched. A scene-wide edit (a species, a brush stroke, the
// terrain) first re-expands the document on a worker and compares it with the last expansion
// (scene::changedTrees): the trees that changed are regrown, the ones that appeared are grown and join
// the end of grown.trees, the ones that went are hidden (scale 0) and keep their slot. Jobs run
// nearest to the viewpoint first and stream into the renderer as they finish: update() swaps between
// frames and never waits for a job. Every tree has a version; a new request supersedes its queued
// job, and a finished result is swapped in only when it is newer than what is shown (dropping all but
// the current version would show nothing while a slider drag sends edits every frame). So once
// regrowth settles, every tree shows the newest document.
#pragma once

#include "grown/grown_scene.h"
#include "grown/ground_cover.h"

#include "engine/lod.h"
#include "engine/renderer.h"
#include "growth/scene/command_json.h"
#include "growth/scene/edit_command.h"
#include "growth/scene/edit_history.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <glm/vec3.hpp>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace sylva {

struct LiveForestOptions {
    // Worker threads for regrowth; 0: oneTBB's workers (all cores but the frame thread's). The window
    // keeps a core for rendering; a headless benchmark joins in with wait().
    int threads = 0;
    // Regrown meshes handed to the renderer per frame, about (at least one tree a frame).
    size_t uploadBytesPerFrame = 16u << 20;
};

class LiveForest {
public:
    // Takes the grown scene; `renderer` already shows it (uploadScene). Without a renderer (a benchmark,
    // a test), update() swaps grown results only.
    LiveForest(GrownScene& grown, engine::Renderer* renderer, const LiveForestOptions& options = {});
    ~LiveForest(); // drops queued jobs and waits for running ones

    // Applies a command through the history; on success schedules regrowth of what it changed.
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
    // Called with the message of every change refused (by the document, the history or a running
    // export; "tree 0 would be invalid: /trees/0/volumes/0/wb: must be in [0, 200], got 214.5"), so the window
    // shows it whichever tool asked.
    using RefusedListener = std::function<void(const std::string&)>;
    void setRefusedListener(RefusedListener listener) { refused_ = std::move(listener); }
    bool canUndo() const { return history_.undoCount() > 0; }
    bool canRedo() const { return history_.redoCount() > 0; }

    // Regrowth runs nearest to this point first (world metres; the camera).
    void setViewpoint(glm::dvec3 position);
    // The tree drawn highlighted (an index into grown.trees), kept through every instance upload.
    void setHighlight(std::optional<size_t> tree);

    // Call once per frame before recording: swaps finished regrowth into the renderer, and refreshes
    // shadows and impostors once edits have settled for `settleSeconds`. Returns the trees swapped in.
    int update(double now, double settleSeconds = 0.5);

    // Saves the document atomically to `path` (the file it was loaded from by default); saved into another
    // folder, its preset paths are rewritten relative to that folder.
    std::string save(const std::string& path);

    // Jobs queued or running (a re-expansion counts as one), and results not swapped in yet: 0 once
    // regrowth has settled.
    size_t pending() const;
    // Blocks until no job is queued or running, the calling thread helping (benchmarks, tests).
    void wait();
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

    using Clock = std::chrono::steady_clock;
    // Called from a worker, one call at a time, as each tree's result is ready for upload (benchmarks).
    using ReadyListener = std::function<void(uint32_t id, Clock::time_point when)>;
    void setReadyListener(ReadyListener listener) { ready_ = std::move(listener); }

private:
    struct Job {
        uint32_t id = 0;
        uint64_t version = 0;
        std::shared_ptr<const scene::Scene> document;  // expandTree() from it, unless `tree` is set
        std::optional<scene::ExpandedTree> tree;        // a re-expansion already expanded it
        std::optional<growth::TreeSpec> shownSpec;     // the spec on screen when queued: same spec, no regrowth
        std::vector<scene::ExpandedTree> followers;    // other trees of its variant template: placed with it
        uint32_t growFrom = UINT32_MAX; // an animation frame: sketch branches from this id part grown
        float growFraction = 1;
        Clock::time_point showAt{};     // not swapped in before this
        double distance = 0;            // from the viewpoint when queued: nearest runs first
    };
    struct Done {
        uint32_t id;
        uint64_t version;
        scene::ExpandedTree tree;
        bool placementOnly = false; // the tree grows as before: only its place, turn, scale or species label changed
        growth::TreeResult result;
        engine::SimplifiedBark bark;
        double seconds;
        Clock::time_point showAt{};
        std::vector<scene::ExpandedTree> followers; // placed when it is swapped in (follow())
    };

    struct Removed {
        uint32_t id;
        uint64_t version;
    };

    std::string step(bool back); // undo (back) or redo
    // After a successful change: re-expand (scene-wide) or regrow `touched`.
    void changed(const std::vector<uint32_t>& touched, bool wholeScene);
    // Gives every tree mesh its species' look now (Renderer::setTreeMeshLook; no change, no work).
    void updateLooks();
    // Queues tree-level regrowth of `ids` from `document` (under mutex_).
    void schedule(const std::vector<uint32_t>& ids, const std::shared_ptr<const scene::Scene>& document);
    // Regrows tree `id` as schedule() does, after animation frames in which its branches from id
    // `growFrom` on grow in (a prediction or propagation of a sketched tree).
    void scheduleGrowIn(uint32_t id, uint32_t growFrom);
    std::optional<uint32_t> sketchNextId(uint32_t id) const;
    // Queues `job`, superseding older generations' jobs for its tree, and spawns a task (under mutex_).
    void enqueue(Job job);
    void hide(uint32_t id, uint64_t version); // under mutex_
    void spawn(std::function<void()> task);
    void runJob(); // a task: the nearest queued job
    void rescan(); // a task: re-expands the newest document and queues what changed
    void grow(Job& job);
    double distanceTo(const glm::dvec3& p) const;
    // Frame thread: a finished tree replaces tree i's result; a tree added live joins grown.trees.
    void swapIn(Done& d, size_t i, bool& rebuild);
    bool join(Done& d); // true when the renderer must rebuild its meshes
    // Trees of the swapped-in tree's template (a species edit of a variant species) take their places
    // and draw its result.
    void follow(Done& d, size_t leader);
    void addMesh(const growth::TreeResult& result, engine::TreeLook look, const engine::SimplifiedBark& bark,
                 bool& rebuild);
    void upload(double now, bool rebuild);
    // Ground cover: placed again on a worker once regrowth settles after a change that may move it (the
    // understory, the terrain, the trees over it), handed to the renderer on the frame thread.
    void placeGroundCover(double now, bool& rebuild);

    GrownScene& grown_;
    engine::Renderer* renderer_;
    scene::Terrain shownTerrain_; // the ground the renderer draws
    scene::EditHistory history_;
    bool lastReplaceable_ = false;
    bool lastDrawnOnly_ = false;    // the last command applied was setWind or setSky (nothing regrows)
    StepListener listener_;
    RefusedListener refused_;
    // Tells refused_ (with the JSON pointer of what was refused, if any) and returns `message`.
    std::string refuse(std::string message, const std::string& pointer = {});
    ReadyListener ready_;
    void notify(scene::ScriptStep::Kind kind, const scene::Command* command = nullptr);

    mutable std::mutex mutex_;
    std::vector<Job> queue_;
    std::vector<Done> done_;
    std::vector<Removed> removed_;                   // deleted or gone in a re-expansion: hide in update()
    uint64_t generation_ = 0;                        // of the document: bumped by every change
    std::unordered_map<uint32_t, uint64_t> requested_; // per tree id: the newest version requested
    std::unordered_map<uint32_t, uint64_t> shown_;     // per tree id: the version on screen
    std::unordered_map<uint32_t, size_t> index_;       // per tree id: its slot in grown.trees
    std::shared_ptr<const scene::Scene> rescanDocument_; // newest document waiting for a re-expansion
    uint64_t rescanGeneration_ = 0;
    bool rescanning_ = false;
    std::vector<scene::ExpandedTree> expanded_;      // the last re-expansion (rescan() only)
    glm::dvec3 viewpoint_{0};
    size_t running_ = 0;
    bool hidden_ = false;                            // a tree was hidden: upload instances again
    std::optional<size_t> highlight_;
    bool coverStale_ = false;                   // the Document or the trees changed since the cover was placed
    std::atomic<bool> coverRunning_{false};     // a placement task is running
    bool hadCover_ = false;                     // the scene had an understory when it was last placed
    std::optional<GroundCover> coverReady_;     // placed, not handed over yet (under mutex_)

    tbb::task_arena arena_;
    size_t uploadBytesPerFrame_;
    tbb::task_group group_;
    tbb::enumerable_thread_specific<growth::TreeBuilder> builders_;

    std::atomic<double> jobDelay_{0};
    bool frozen_ = false;
    double lastSwap_ = -1;
    uint64_t swaps_ = 0;
};

} // namespace sylva
