#include "forest_grower.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <mutex>

namespace growth {

namespace {

// What one worker thread keeps between trees.
struct Worker {
    TreeBuilder builder;
    TreeResult result; // growEach's buffer
};

// Runs build(worker, i) for every spec in parallel, timing each and reporting progress.
void forEachTree(size_t count, const ForestOptions& options, const std::function<void(Worker&, size_t, double)>& done,
                 const std::function<void(Worker&, size_t)>& build)
{
    tbb::enumerable_thread_specific<Worker> workers;
    std::atomic<size_t> finishedCount{0};
    std::mutex progressMutex;

    tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
    arena.execute([&] {
        // Grain 1: a tree is 0.1-10 ms of work, far above oneTBB's per-task cost (~50 ns), and trees
        // vary in size, so stealing single trees balances best.
        tbb::parallel_for(tbb::blocked_range<size_t>(0, count, 1), [&](const tbb::blocked_range<size_t>& range) {
            Worker& worker = workers.local();
            for (size_t i = range.begin(); i != range.end(); ++i) {
                auto t0 = std::chrono::steady_clock::now();
                build(worker, i);
                done(worker, i, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
                size_t finished = finishedCount.fetch_add(1) + 1;
                if (options.progress) {
                    std::lock_guard lock(progressMutex);
                    options.progress({finished, count});
                }
            }
        });
    });
}

} // namespace

void ForestGrower::grow(std::span<const TreeSpec> specs, std::vector<TreeResult>& results,
                        const ForestOptions& options, std::vector<double>* seconds)
{
    results.resize(specs.size());
    if (seconds)
        seconds->assign(specs.size(), 0.0);
    forEachTree(
        specs.size(), options,
        [&](Worker&, size_t i, double s) {
            if (seconds)
                (*seconds)[i] = s;
        },
        [&](Worker& w, size_t i) { w.builder.build(specs[i], results[i], options.build); });
}

void ForestGrower::growEach(std::span<const TreeSpec> specs, const ForestOptions& options,
                            const std::function<void(size_t, const TreeResult&, double)>& each)
{
    forEachTree(
        specs.size(), options, [&](Worker& w, size_t i, double s) { each(i, w.result, s); },
        [&](Worker& w, size_t i) { w.builder.build(specs[i], w.result, options.build); });
}

} // namespace growth
