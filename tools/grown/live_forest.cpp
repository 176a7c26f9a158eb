#include "grown/live_forest.h"

#include "grown/render_scene.h"

#include "growth/scene/expand.h"
#include "growth/scene/scene_save.h"
#include "growth/tree_builder.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <thread>

namespace sylva {
namespace {

// A version is the document generation it was expanded from, shifted, with the animation frame in the
// low bits (kFinalFrame for the tree itself): frames of one generation do not supersede each other.
constexpr int kFrameBits = 2;
constexpr uint64_t kFinalFrame = 3;
uint64_t generationOf(uint64_t version) { return version >> kFrameBits; }

size_t resultBytes(const growth::TreeResult& r)
{
    return r.bark.vertices.size() * sizeof(r.bark.vertices[0]) + r.bark.tubes.size() * sizeof(r.bark.tubes[0]) +
           r.leaves.size() * sizeof(r.leaves[0]);
}

int workersAvailable() { return std::max(1, int(std::thread::hardware_concurrency()) - 1); }

int arenaThreads(const LiveForestOptions& options) { return options.threads > 0 ? options.threads : workersAvailable(); }

// The window's frame thread never joins: no slot for it. A caller asking for more threads than oneTBB
// has workers (a benchmark using every core) joins in wait(): one slot for it.
unsigned reservedSlots(const LiveForestOptions& options) { return arenaThreads(options) > workersAvailable() ? 1u : 0u; }

} // namespace

LiveForest::LiveForest(GrownScene& grown, engine::Renderer* renderer, const LiveForestOptions& options)
    : grown_(grown), renderer_(renderer), shownTerrain_(grown.scene.terrain), expanded_(grown.trees),
      arena_(arenaThreads(options), reservedSlots(options)), uploadBytesPerFrame_(options.uploadBytesPerFrame)
{
    for (size_t i = 0; i < grown_.trees.size(); ++i)
        index_[grown_.trees[i].id] = i;
    hadCover_ = !grown_.scene.understory.empty();
}

LiveForest::~LiveForest()
{
    {
        std::lock_guard lock(mutex_);
        queue_.clear();
        rescanDocument_.reset();
    }
    wait();
}

std::optional<size_t> LiveForest::indexOf(uint32_t id) const
{
    auto it = index_.find(id);
    return it == index_.end() ? std::nullopt : std::optional<size_t>(it->second);
}

void LiveForest::setViewpoint(glm::dvec3 position)
{
    std::lock_guard lock(mutex_);
    viewpoint_ = position;
}

void LiveForest::setHighlight(std::optional<size_t> tree)
{
    highlight_ = tree;
    hidden_ = true;
    upload(lastSwap_, false);
}

double LiveForest::distanceTo(const glm::dvec3& p) const { return glm::length(p - viewpoint_); }

std::string LiveForest::apply(const scene::Command& command, bool replaceLast)
{
    if (frozen_)
        return refuse("exporting: edits wait until the export is written");
    // Wind and sky change how the scene is drawn, no tree or tuft: nothing to re-expand or re-place (a
    // slider's every step would otherwise start a rescan). The window reads them from the document.
    const bool drawnOnly = std::holds_alternative<scene::SetWind>(command) || std::holds_alternative<scene::SetSky>(command);
    if (replaceLast && lastReplaceable_ && canUndo()) {
        scene::HistoryStep undone = history_.undo(grown_.scene);
        if (!undone.ok)
            return refuse(undone.error.reason);
        notify(scene::ScriptStep::Kind::Undo);
        lastReplaceable_ = false;
        if (!lastDrawnOnly_)
            changed(undone.touched, undone.wholeScene);
    }
    // Predictions and propagations grow in over a fraction of a second (docs/sketch-model.md).
    const auto* sketchEdit = std::get_if<scene::SketchEdit>(&command);
    const bool growsIn = sketchEdit && (sketchEdit->op == scene::SketchOp::Predict || sketchEdit->op == scene::SketchOp::Propagate);
    const std::optional<uint32_t> growFrom = growsIn ? sketchNextId(sketchEdit->tree) : std::nullopt;
    scene::ApplyResult r = history_.apply(grown_.scene, command);
    if (!r.ok)
        return refuse(r.error.reason, r.error.pointer);
    lastReplaceable_ = true;
    lastDrawnOnly_ = drawnOnly;
    notify(scene::ScriptStep::Kind::Apply, &command);
    if (growFrom && indexOf(sketchEdit->tree))
        scheduleGrowIn(sketchEdit->tree, *growFrom);
    else if (!drawnOnly)
        changed(r.touched, r.wholeScene);
    return {};
}

std::string LiveForest::undo() { return step(true); }

std::string LiveForest::redo() { return step(false); }

std::string LiveForest::step(bool back)
{
    if (frozen_)
        return refuse("exporting: edits wait until the export is written");
    scene::HistoryStep s = back ? history_.undo(grown_.scene) : history_.redo(grown_.scene);
    lastReplaceable_ = false;
    if (!s.ok)
        return refuse(s.error.reason);
    notify(back ? scene::ScriptStep::Kind::Undo : scene::ScriptStep::Kind::Redo);
    changed(s.touched, s.wholeScene);
    return {};
}

std::string LiveForest::refuse(std::string message, const std::string& pointer)
{
    if (refused_)
        refused_(pointer.empty() ? message : pointer + ": " + message);
    return message;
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

void LiveForest::updateLooks()
{
    if (!renderer_)
        return;
    for (size_t i = 0; i < grown_.trees.size(); ++i) {
        const scene::ExpandedTree& t = grown_.trees[i];
        // A renamed species' trees keep their look until their placement jobs give them the new name.
        if (!t.species.empty() && scene::findSpecies(grown_.scene, t.species))
            renderer_->setTreeMeshLook(uint32_t(grown_.resultOfTree[i]), treeLook(grown_.scene, t));
    }
}

void LiveForest::changed(const std::vector<uint32_t>& touched, bool wholeScene)
{
    if (wholeScene) // a species' look is drawn, not grown: its meshes take it at once, without a job
        updateLooks();
    coverStale_ = true;
    std::lock_guard lock(mutex_);
    ++generation_;
    auto document = std::make_shared<const scene::Scene>(grown_.scene);
    // A re-expansion not started yet takes the newest document, whatever changed since it was asked for.
    if (rescanDocument_ || wholeScene) {
        rescanDocument_ = document;
        rescanGeneration_ = generation_;
        if (!rescanning_) {
            rescanning_ = true;
            spawn([this] { rescan(); });
        }
    }
    if (!wholeScene)
        schedule(touched, document);
}

void LiveForest::schedule(const std::vector<uint32_t>& ids, const std::shared_ptr<const scene::Scene>& document)
{
    for (uint32_t id : ids) {
        if (!scene::hasTree(*document, id)) {
            // Deleted (or an added tree undone): hidden at once; its slot stays, so indices into
            // grown.trees held elsewhere (the selection) stay valid.
            hide(id, generation_ << kFrameBits | kFinalFrame);
            continue;
        }
        Job job;
        job.id = id;
        job.version = generation_ << kFrameBits | kFinalFrame;
        job.document = document;
        if (std::optional<size_t> i = indexOf(id)) {
            job.distance = distanceTo(grown_.trees[*i].position);
            job.shownSpec = grown_.trees[*i].spec; // a tree moved or turned needs no regrowth
        }
        enqueue(std::move(job));
    }
}

void LiveForest::hide(uint32_t id, uint64_t version)
{
    uint64_t& requested = requested_[id];
    if (requested > version)
        return;
    requested = version;
    std::erase_if(queue_, [&](const Job& j) { return j.id == id; });
    removed_.push_back({id, version});
}

void LiveForest::enqueue(Job job)
{
    uint64_t& requested = requested_[job.id];
    if (generationOf(requested) > generationOf(job.version))
        return; // a newer document already asked for this tree
    requested = std::max(requested, job.version);
    // A newer generation supersedes queued jobs and animation frames not shown yet.
    const uint64_t generation = generationOf(job.version);
    std::erase_if(queue_, [&](const Job& j) { return j.id == job.id && generationOf(j.version) < generation; });
    std::erase_if(done_, [&](const Done& d) {
        return d.id == job.id && generationOf(d.version) < generation && d.showAt > Clock::now();
    });
    queue_.push_back(std::move(job));
    spawn([this] { runJob(); });
}

void LiveForest::spawn(std::function<void()> task)
{
    arena_.execute([&] { group_.run(std::move(task)); });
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
    // Three frames a tenth of a second apart, then the tree itself; the workers make them at once and
    // update() swaps each in at its time.
    constexpr float kFractions[] = {0.25f, 0.5f, 0.75f, 1.0f};
    constexpr auto kStep = std::chrono::milliseconds(100);
    std::lock_guard lock(mutex_);
    ++generation_;
    auto document = std::make_shared<const scene::Scene>(grown_.scene);
    const Clock::time_point start = Clock::now();
    for (uint64_t k = 0; k < 4; ++k) {
        Job job;
        job.id = id;
        job.version = generation_ << kFrameBits | k;
        job.document = document;
        job.growFrom = kFractions[k] < 1 ? growFrom : UINT32_MAX;
        job.growFraction = kFractions[k];
        job.showAt = start + int(k) * kStep;
        job.distance = -1 + 0.1 * double(k); // frames in order, before other trees
        enqueue(std::move(job));
    }
}

size_t LiveForest::pending() const
{
    std::lock_guard lock(mutex_);
    return queue_.size() + running_ + (rescanning_ ? 1 : 0) + done_.size();
}

void LiveForest::wait()
{
    arena_.execute([&] { group_.wait(); });
}

void LiveForest::rescan()
{
    for (;;) {
        std::shared_ptr<const scene::Scene> document;
        uint64_t generation = 0;
        {
            std::lock_guard lock(mutex_);
            document = std::move(rescanDocument_);
            generation = rescanGeneration_;
            if (!document) {
                rescanning_ = false;
                return;
            }
        }
        // Commands leave only documents that expand (they check the trees they change).
        scene::ExpandResult expanded = scene::expandScene(*document, grown_.path);
        if (!expanded.errors.empty())
            continue;
        std::vector<uint32_t> ids = scene::changedTrees(expanded_, expanded.trees);
        auto byId = [](const scene::ExpandedTree& t, uint32_t id) { return t.id < id; };
        const uint64_t version = generation << kFrameBits | kFinalFrame;
        std::lock_guard lock(mutex_);
        std::vector<Job> jobs;
        std::unordered_map<uint64_t, size_t> templateJob; // a changed variant template: its one job
        for (uint32_t id : ids) {
            auto it = std::lower_bound(expanded.trees.begin(), expanded.trees.end(), id, byId);
            if (it == expanded.trees.end() || it->id != id) {
                hide(id, version);
                continue;
            }
            auto old = std::lower_bound(expanded_.begin(), expanded_.end(), id, byId);
            const bool known = old != expanded_.end() && old->id == id;
            // Trees of one variant template grow one tree: a template that changed is grown once, its
            // other trees follow its job.
            const bool variant = known && it->variant >= 0 && old->templateKey == it->templateKey &&
                                 !growth::sameSpec(old->spec, it->spec);
            if (auto t = templateJob.find(it->templateKey); variant && t != templateJob.end()) {
                requested_[id] = std::max(requested_[id], version);
                jobs[t->second].followers.push_back(*it);
                continue;
            }
            if (variant)
                templateJob[it->templateKey] = jobs.size();
            Job& job = jobs.emplace_back();
            job.id = id;
            job.version = version;
            job.tree = *it;
            job.distance = distanceTo(it->position);
            if (known)
                job.shownSpec = old->spec; // e.g. a renamed species: same trees, new label
        }
        for (Job& job : jobs)
            enqueue(std::move(job));
        expanded_ = std::move(expanded.trees);
    }
}

void LiveForest::runJob()
{
    Job job;
    {
        std::lock_guard lock(mutex_);
        if (queue_.empty())
            return; // superseded before it ran
        auto nearest = std::min_element(queue_.begin(), queue_.end(),
                                        [](const Job& a, const Job& b) { return a.distance < b.distance; });
        job = std::move(*nearest);
        queue_.erase(nearest);
        running_++;
    }
    grow(job);
}

void LiveForest::grow(Job& job)
{
    if (double delay = jobDelay_.load(); delay > 0)
        std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    const Clock::time_point t0 = Clock::now();
    Done done{job.id, job.version, {}, false, {}, {}, 0, job.showAt, std::move(job.followers)};
    bool ok = true;
    if (job.tree) {
        done.tree = std::move(*job.tree);
    } else {
        scene::ExpandResult expanded = scene::expandTree(*job.document, job.id, grown_.path);
        ok = expanded.errors.empty() && expanded.trees.size() == 1;
        if (ok)
            done.tree = std::move(expanded.trees[0]);
    }
    if (ok && job.growFrom == UINT32_MAX && job.shownSpec && growth::sameSpec(*job.shownSpec, done.tree.spec)) {
        done.placementOnly = true; // the frame thread keeps the mesh and moves the instance
    } else if (ok) {
        growth::BuildOptions options;
        options.sketchGrowFrom = job.growFrom;
        options.sketchGrowFraction = job.growFraction;
        builders_.local().build(done.tree.spec, done.result, options);
        engine::TreeMeshDesc mesh = meshDesc(done.result);
        done.bark = engine::quickSimplifiedBark(mesh);
    }
    const Clock::time_point t1 = Clock::now();
    done.seconds = std::chrono::duration<double>(t1 - t0).count();
    std::lock_guard lock(mutex_);
    running_--;
    if (!ok)
        return;
    if (ready_)
        ready_(done.id, t1);
    done_.push_back(std::move(done));
}

int LiveForest::update(double now, double settleSeconds)
{
    if (frozen_)
        return 0;
    std::vector<Done> finished;
    std::vector<Removed> removed;
    {
        // Animation frames wait for their time.
        std::lock_guard lock(mutex_);
        const Clock::time_point t = Clock::now();
        auto due = std::stable_partition(done_.begin(), done_.end(), [&](const Done& d) { return d.showAt <= t; });
        finished.assign(std::make_move_iterator(done_.begin()), std::make_move_iterator(due));
        done_.erase(done_.begin(), due);
        removed.swap(removed_);
    }
    for (const Removed& r : removed) {
        uint64_t& shown = shown_[r.id];
        if (shown > r.version)
            continue;
        shown = r.version; // an older result finishing later must not bring it back
        if (std::optional<size_t> i = indexOf(r.id)) {
            grown_.trees[*i].scale = 0;
            hidden_ = true;
        }
    }
    // Newest first per tree, so one frame swaps each tree at most once.
    std::stable_sort(finished.begin(), finished.end(), [](const Done& a, const Done& b) { return a.version > b.version; });
    bool rebuild = false;
    int swapped = 0;
    size_t bytes = 0;
    for (size_t k = 0; k < finished.size(); ++k) {
        Done& d = finished[k];
        // A frame uploads at most about uploadBytesPerFrame of regrown meshes: the rest waits a frame, so
        // a species edit of hundreds of trees streams in instead of stalling one frame.
        if (bytes > 0 && bytes + resultBytes(d.result) > uploadBytesPerFrame_ && !d.placementOnly) {
            std::lock_guard lock(mutex_);
            done_.insert(done_.end(), std::make_move_iterator(finished.begin() + std::ptrdiff_t(k)),
                         std::make_move_iterator(finished.end()));
            break;
        }
        bytes += d.placementOnly ? 0 : resultBytes(d.result);
        uint64_t& shown = shown_[d.id];
        if (d.version <= shown)
            continue; // older than what is on screen (or than its deletion)
        shown = d.version;
        std::optional<size_t> i = indexOf(d.id);
        if (!i) {
            rebuild = join(d) || rebuild;
            continue;
        }
        swapIn(d, *i, rebuild);
        follow(d, *i);
        ++swapped;
        ++swaps_;
        lastSwap_ = now;
    }
    coverStale_ = coverStale_ || swapped > 0 || rebuild; // the canopy over the cover changed
    placeGroundCover(now, rebuild);
    upload(now, rebuild);
    if (renderer_ && !(grown_.scene.terrain == shownTerrain_)) {
        // The ground changed (a terrain stroke, or its undo): the trees come with the re-expansion.
        shownTerrain_ = grown_.scene.terrain;
        uploadTerrain(grown_, *renderer_);
    }
    if (renderer_ && renderer_->shadowsStale() && pending() == 0 && now - lastSwap_ >= settleSeconds)
        renderer_->refreshShadowsAndImpostors();
    return swapped;
}

void LiveForest::swapIn(Done& d, size_t i, bool& rebuild)
{
    size_t result = grown_.resultOfTree[i];
    std::vector<size_t> sharers; // the other trees drawing this tree's result (a species variant)
    for (size_t j = 0; j < grown_.trees.size(); ++j)
        if (j != i && grown_.resultOfTree[j] == result)
            sharers.push_back(j);
    // Trees of one template share one spec, so a template that changed (a species edit) changed for all
    // of its trees: the first of them to finish replaces the shared result, the others only take their
    // places. A tree that left its template (made unique) gets a mesh of its own.
    const bool sameTemplate = !sharers.empty() && grown_.trees[i].templateKey == d.tree.templateKey;
    if ((d.placementOnly || sameTemplate) && growth::sameSpec(grown_.trees[i].spec, d.tree.spec)) {
        grown_.trees[i] = std::move(d.tree);
        hidden_ = true; // instances again: moved, turned or rescaled
        coverStale_ = true;
        if (renderer_) // a species' look edited: the same mesh, drawn with the new look
            renderer_->setTreeMeshLook(uint32_t(result), treeLook(grown_.scene, grown_.trees[i]));
        return;
    }
    const bool moved = grown_.trees[i].position != d.tree.position || grown_.trees[i].rotation != d.tree.rotation ||
                       grown_.trees[i].scale != d.tree.scale;
    hidden_ = hidden_ || moved;
    if (sameTemplate)
        for (size_t j : sharers)
            grown_.trees[j].spec = d.tree.spec; // their own results, when they come, only place them
    grown_.trees[i] = std::move(d.tree);
    if (!sharers.empty() && !sameTemplate) {
        grown_.resultOfTree[i] = grown_.results.size();
        grown_.results.push_back(std::move(d.result));
        grown_.seconds.push_back(d.seconds);
        addMesh(grown_.results.back(), treeLook(grown_.scene, grown_.trees[i]), d.bark, rebuild);
        return;
    }
    grown_.results[result] = std::move(d.result);
    grown_.seconds[result] = d.seconds;
    if (renderer_ && !renderer_->updateTreeMesh(uint32_t(result),
                                                meshDesc(grown_.results[result], treeLook(grown_.scene, grown_.trees[i])),
                                                d.bark))
        rebuild = true;
}

void LiveForest::follow(Done& d, size_t leader)
{
    for (scene::ExpandedTree& f : d.followers) {
        std::optional<size_t> j = indexOf(f.id);
        uint64_t& shown = shown_[f.id];
        if (!j || d.version <= shown)
            continue;
        {
            std::lock_guard lock(mutex_);
            if (generationOf(requested_[f.id]) > generationOf(d.version))
                continue; // edited on its own since: its newer job places it
        }
        shown = d.version;
        // Same template, same spec: it draws the leader's result (sharing it again if it held a copy).
        grown_.resultOfTree[*j] = grown_.resultOfTree[leader];
        grown_.trees[*j] = std::move(f);
        hidden_ = true;
    }
}

void LiveForest::addMesh(const growth::TreeResult& result, engine::TreeLook look, const engine::SimplifiedBark& bark,
                         bool& rebuild)
{
    hidden_ = true; // a new instance, or one that draws another mesh
    if (renderer_ && !rebuild) {
        std::optional<uint32_t> mesh = renderer_->addTreeMesh(meshDesc(result, look), bark);
        rebuild = !mesh || *mesh != grown_.results.size() - 1;
    }
}

bool LiveForest::join(Done& d)
{
    index_[d.id] = grown_.trees.size();
    grown_.trees.push_back(std::move(d.tree));
    grown_.resultOfTree.push_back(grown_.results.size());
    grown_.results.push_back(std::move(d.result));
    grown_.seconds.push_back(d.seconds);
    ++swaps_;
    bool rebuild = false;
    addMesh(grown_.results.back(), treeLook(grown_.scene, grown_.trees.back()), d.bark, rebuild);
    return rebuild;
}

void LiveForest::upload(double now, bool rebuild)
{
    if (!rebuild && !hidden_)
        return;
    hidden_ = false;
    lastSwap_ = now;
    if (!renderer_)
        return;
    if (rebuild)
        uploadScene(grown_, *renderer_); // the arenas were full: every mesh again, then the instances
    std::vector<engine::TreeInstanceDesc> instances = sceneInstances(grown_);
    if (highlight_ && *highlight_ < instances.size())
        instances[*highlight_].highlighted = true;
    renderer_->updateInstances(instances);
}

void LiveForest::placeGroundCover(double now, bool& rebuild)
{
    std::optional<GroundCover> ready;
    {
        std::lock_guard lock(mutex_);
        ready.swap(coverReady_);
    }
    if (ready) {
        lastSwap_ = now;
        if (renderer_ && !rebuild && !sylva::updateGroundCover(*ready, *renderer_))
            rebuild = true; // its tuft shapes changed (a layer added or reshaped): uploadScene places them
    }
    // Placed again once the trees over it have settled, from a copy of the Document and the canopy.
    const bool cover = !grown_.scene.understory.empty();
    if (!coverStale_ || coverRunning_ || (!cover && !hadCover_) || pending() > 0)
        return;
    coverStale_ = false;
    coverRunning_ = true;
    hadCover_ = cover;
    auto document = std::make_shared<const scene::Scene>(grown_.scene);
    auto canopy = std::make_shared<const std::vector<scene::CanopyDisc>>(canopyDiscs(grown_));
    spawn([this, document, canopy] {
        GroundCover placed = makeGroundCover(*document, *canopy);
        std::lock_guard lock(mutex_);
        coverReady_ = std::move(placed);
        coverRunning_ = false;
    });
}

std::string LiveForest::save(const std::string& path)
{
    // Saved into another folder than the scene's (--save), preset paths are rewritten to still resolve.
    scene::WriteResult w =
        scene::saveScene(grown_.scene, path, {.presetFolder = std::filesystem::path(grown_.path).parent_path()});
    return w.ok ? std::string() : w.error;
}

} // namespace sylva
