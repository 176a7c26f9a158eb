#include "forest_grower.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <mutex>

namespace growth {

void ForestGrower::grow(std::span<const TreeSpec> specs, std::vector<TreeResult>& results,
                        const ForestOptions& options, std::vector<double>* seconds)
{
    results.resize(specs.size());
    if (seconds)
        seconds->assign(specs.size(), 0.0);
    tbb::enumerable_thread_specific<TreeBuilder> builders;
    std::atomic<size_t> done{0};
    std::mutex progressMutex;

    tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
    arena.execute([&] {
        // Grain 1: a tree is 0.1-10 ms of work, far above oneTBB's per-task cost (~50 ns), and trees
        // vary in size, so stealing single trees balances best.
        tbb::parallel_for(tbb::blocked_range<size_t>(0, specs.size(), 1), [&](const tbb::blocked_range<size_t>& range) {
            TreeBuilder& builder = builders.local();
            for (size_t i = range.begin(); i != range.end(); ++i) {
                auto t0 = std::chrono::steady_clock::now();
                builder.build(specs[i], results[i], options.build);
                if (seconds)
                    (*seconds)[i] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                size_t finished = done.fetch_add(1) + 1;
                if (options.progress) {
                    std::lock_guard lock(progressMutex);
                    options.progress({finished, specs.size()});
                }
            }
        });
    });
}

} // namespace growth
