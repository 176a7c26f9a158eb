// Grows many trees in parallel with oneTBB: one task per tree, each worker with its own TreeBuilder,
// results stored by input index (never by completion order), so the output is the same for every
// thread count and schedule.
#pragma once

#include "tree_builder.h"

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace growth {

struct ForestProgress {
    size_t done;
    size_t total;
};

struct ForestOptions {
    int threads = 0;  // worker threads; 0 = oneTBB's default (all cores)
    BuildOptions build;
    // Called after each finished tree from a worker thread, never concurrently with itself.
    std::function<void(ForestProgress)> progress;
};

class ForestGrower {
public:
    // Builds results[i] from specs[i] for every i (results is resized; its elements' buffers are
    // reused). seconds, if given, receives each tree's build time. Every spec must validate.
    void grow(std::span<const TreeSpec> specs, std::vector<TreeResult>& results, const ForestOptions& options,
              std::vector<double>* seconds = nullptr);

    // Builds every spec as grow() does but keeps no result: each(i, result, seconds) is called on the
    // worker that built specs[i], with that worker's one result buffer (reused for its next tree), so
    // memory holds one tree per worker whatever the count. Calls for different i may run concurrently.
    void growEach(std::span<const TreeSpec> specs, const ForestOptions& options,
                  const std::function<void(size_t, const TreeResult&, double)>& each);
};

} // namespace growth
