#include "grown/live_forest.h"

#include "grown/render_scene.h"

#include "engine/lod.h"
#include "growth/scene/expand.h"
#include "growth/scene/scene_save.h"
#include "growth/tree_builder.h"

#include <algorithm>
#include <chrono>

namespace sylva {

LiveForest::LiveForest(GrownScene& grown, engine::Renderer& renderer)
    : grown_(grown), renderer_(renderer), versions_(grown.trees.size(), 0), shown_(grown.trees.size(), 0),
      snapshot_(grown.scene)
{
    worker_ = std::thread([this] { work(); });
}

LiveForest::~LiveForest()
{
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
        queue_.clear();
    }
    wake_.notify_all();
    worker_.join();
}

std::optional<size_t> LiveForest::indexOf(uint32_t id) const
{
    for (size_t i = 0; i < grown_.trees.size(); ++i)
        if (grown_.trees[i].id == id)
            return i;
    return std::nullopt;
}

std::string LiveForest::apply(const scene::Command& command, bool replaceLast)
{
    if (frozen_)
        return "exporting: edits wait until the export is written";
    if (replaceLast && lastReplaceable_ && canUndo()) {
        scene::HistoryStep undone = history_.undo(grown_.scene);
        if (!undone.ok)
            return undone.error.reason;
        notify(scene::ScriptStep::Kind::Undo);
        lastReplaceable_ = false;
        schedule(undone.touched);
    }
    // Predictions and propagations grow in over a fraction of a second (docs/sketch-model.md).
    const auto* sketchEdit = std::get_if<scene::SketchEdit>(&command);
    const bool growsIn = sketchEdit && (sketchEdit->op == scene::SketchOp::Predict || sketchEdit->op == scene::SketchOp::Propagate);
    const std::optional<uint32_t> growFrom = growsIn ? sketchNextId(sketchEdit->tree) : std::nullopt;
    scene::ApplyResult r = history_.apply(grown_.scene, command);
    if (!r.ok)
        return r.error.reason;
    lastReplaceable_ = true;
    notify(scene::ScriptStep::Kind::Apply, &command);
    if (growFrom && indexOf(sketchEdit->tree))
        scheduleGrowIn(sketchEdit->tree, *growFrom);
    else
        schedule(r.touched);
    return {};
}

std::string LiveForest::undo() { return step(true); }

std::string LiveForest::redo() { return step(false); }

std::string LiveForest::step(bool back)
{
    if (frozen_)
        return "exporting: edits wait until the export is written";
    scene::HistoryStep s = back ? history_.undo(grown_.scene) : history_.redo(grown_.scene);
    lastReplaceable_ = false;
    if (!s.ok)
        return s.error.reason;
    notify(back ? scene::ScriptStep::Kind::Undo : scene::ScriptStep::Kind::Redo);
    schedule(s.touched);
    return {};
}

void LiveForest::notify(scene::ScriptStep::Kind kind, const scene::Command* command)
{
    if (!listener_)
        return;
    scene::ScriptStep step;
    step.kind = kind;
    if (command)
        step.command = *command;
    listener_(step);
}

void LiveForest::schedule(const std::vector<uint32_t>& ids)
{
    std::lock_guard lock(mutex_);
    snapshot_ = grown_.scene;
    for (uint32_t id : ids) {
        std::optional<size_t> i = indexOf(id);
        const bool exists = scene::hasTree(grown_.scene, id);
        if (i && !exists) {
            // Deleted (or an added tree undone): hidden at once; its slot stays, so indices into
            // grown.trees held elsewhere (the selection) stay valid.
            grown_.trees[*i].scale = 0;
            ++versions_[*i];
            hidden_ = true;
            continue;
        }
        if (!exists)
            continue;
        // A tree added live is grown like an edited one and joins the forest when it is done.
        uint64_t version = i ? ++versions_[*i] : ++newVersions_[id];
        // A newer version supersedes any queued job for the same tree (and animation frames not shown yet).
        std::erase_if(queue_, [&](const Job& j) { return j.id == id; });
        std::erase_if(done_, [&](const Done& d) { return d.id == id && d.showAt > Clock::now(); });
        queue_.push_back({id, version});
    }
    wake_.notify_one();
}

std::optional<uint32_t> LiveForest::sketchNextId(uint32_t id) const
{
    for (const scene::Tree& t : grown_.scene.trees)
        if (t.id == id && t.sketch)
            return t.sketch->nextId;
    return std::nullopt;
}

void LiveForest::scheduleGrowIn(uint32_t id, uint32_t growFrom)
{
    // Three frames a tenth of a second apart, then the tree itself; the worker makes them at once
    // and update() swaps each in at its time.
    constexpr float kFractions[] = {0.25f, 0.5f, 0.75f, 1.0f};
    constexpr auto kStep = std::chrono::milliseconds(100);
    std::lock_guard lock(mutex_);
    snapshot_ = grown_.scene;
    const size_t i = *indexOf(id);
    std::erase_if(queue_, [&](const Job& j) { return j.id == id; });
    std::erase_if(done_, [&](const Done& d) { return d.id == id; });
    const Clock::time_point start = Clock::now();
    for (int k = 0; k < 4; ++k)
        queue_.push_back({id, ++versions_[i], kFractions[k] < 1 ? growFrom : UINT32_MAX, kFractions[k], start + k * kStep});
    wake_.notify_one();
}

size_t LiveForest::pending() const
{
    std::lock_guard lock(mutex_);
    return queue_.size() + running_;
}

void LiveForest::work()
{
    growth::TreeBuilder builder; // buffers reused across regrowths
    for (;;) {
        Job job;
        scene::Scene document;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || !queue_.empty(); });
            if (stop_)
                return;
            job = queue_.front();
            queue_.pop_front();
            document = snapshot_;
            running_++;
        }
        if (double delay = jobDelay_.load(); delay > 0)
            std::this_thread::sleep_for(std::chrono::duration<double>(delay));
        auto t0 = std::chrono::steady_clock::now();
        scene::ExpandResult expanded = scene::expandTree(document, job.id, grown_.path);
        Done done{job.id, job.version, {}, {}, {}, 0, job.showAt};
        bool ok = expanded.errors.empty() && expanded.trees.size() == 1;
        if (ok) {
            done.tree = std::move(expanded.trees[0]);
            growth::BuildOptions options;
            options.sketchGrowFrom = job.growFrom;
            options.sketchGrowFraction = job.growFraction;
            builder.build(done.tree.spec, done.result, options);
            engine::TreeMeshDesc mesh = meshDesc(done.result);
            done.bark = engine::quickSimplifiedBark(mesh.vertices, mesh.indices);
        }
        done.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::lock_guard lock(mutex_);
        running_--;
        if (ok)
            done_.push_back(std::move(done));
    }
}

int LiveForest::update(double now, double settleSeconds)
{
    if (frozen_)
        return 0;
    std::vector<Done> finished;
    {
        // Animation frames wait for their time.
        std::lock_guard lock(mutex_);
        const Clock::time_point t = Clock::now();
        auto due = std::stable_partition(done_.begin(), done_.end(), [&](const Done& d) { return d.showAt <= t; });
        finished.assign(std::make_move_iterator(done_.begin()), std::make_move_iterator(due));
        done_.erase(done_.begin(), due);
    }
    // Newest first per tree, so one frame swaps each tree at most once.
    std::stable_sort(finished.begin(), finished.end(), [](const Done& a, const Done& b) { return a.version > b.version; });
    int swapped = 0;
    bool rebuild = false;
    for (Done& d : finished) {
        std::optional<size_t> i = indexOf(d.id);
        if (!i) {
            rebuild = join(d) || rebuild;
            continue;
        }
        if (d.version <= shown_[*i] || !scene::hasTree(grown_.scene, d.id))
            continue; // older than what is on screen, or deleted since (a hidden tree stays hidden)
        shown_[*i] = d.version;
        size_t result = grown_.resultOfTree[*i];
        bool shared = false;
        for (size_t j = 0; j < grown_.trees.size(); ++j)
            shared = shared || (j != *i && grown_.resultOfTree[j] == result);
        if (shared) {
            // The tree drew a shared template (a species variant) and is now unique: it needs its own
            // mesh, which only a rebuild of the arenas gives.
            grown_.resultOfTree[*i] = grown_.results.size();
            grown_.results.push_back(std::move(d.result));
            grown_.seconds.push_back(d.seconds);
            grown_.trees[*i] = std::move(d.tree);
            rebuild = true;
            continue;
        }
        grown_.results[result] = std::move(d.result);
        grown_.seconds[result] = d.seconds;
        grown_.trees[*i] = std::move(d.tree);
        if (!renderer_.updateTreeMesh(uint32_t(result), meshDesc(grown_.results[result]), d.bark))
            rebuild = true;
        ++swapped;
        ++swaps_;
        lastSwap_ = now;
    }
    if (rebuild || hidden_) {
        hidden_ = false;
        uploadScene(grown_, renderer_);
        lastSwap_ = now;
    }
    if (renderer_.shadowsStale() && pending() == 0 && now - lastSwap_ >= settleSeconds)
        renderer_.refreshShadowsAndImpostors();
    return swapped;
}

bool LiveForest::join(Done& d)
{
    auto it = newVersions_.find(d.id);
    if (it == newVersions_.end() || it->second != d.version || !scene::hasTree(grown_.scene, d.id))
        return false; // superseded, or no longer in the document
    newVersions_.erase(it);
    grown_.trees.push_back(std::move(d.tree));
    grown_.resultOfTree.push_back(grown_.results.size());
    grown_.results.push_back(std::move(d.result));
    grown_.seconds.push_back(d.seconds);
    versions_.push_back(d.version);
    shown_.push_back(d.version);
    ++swaps_;
    return true;
}

std::string LiveForest::save(const std::string& path)
{
    scene::WriteResult w = scene::saveScene(grown_.scene, path);
    return w.ok ? std::string() : w.error;
}

} // namespace sylva
