// ForestGrower::growEach: the same trees as grow(), whatever the thread count, with one result buffer
// per worker (docs/forest.md, "Streaming").
#include "growth/forest_grower.h"
#include "growth/rng.h"
#include "growth/tree_hash.h"

#include "test_trees.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <mutex>
#include <set>
#include <vector>

using namespace growth;

namespace {

std::vector<TreeSpec> forest()
{
    std::vector<TreeSpec> specs;
    for (uint64_t i = 0; i < 24; ++i)
        specs.push_back(i % 2 ? growth::testing::twoVolumeTree(hash64(77, i)) : growth::testing::independentTree(hash64(77, i)));
    return specs;
}

TEST(Stream, GivesTheTreesGrowGivesOnOneTwoAndEightThreads)
{
    const std::vector<TreeSpec> specs = forest();
    std::vector<TreeResult> held;
    ForestGrower().grow(specs, held, {});
    for (int threads : {1, 2, 8}) {
        tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, size_t(threads));
        ForestOptions options;
        options.threads = threads;
        std::vector<uint64_t> hashes(specs.size(), 0);
        std::vector<size_t> leaves(specs.size(), 0);
        std::set<const TreeResult*> buffers;
        std::mutex mutex;
        ForestGrower().growEach(specs, options, [&](size_t i, const TreeResult& r, double seconds) {
            hashes[i] = hashTree(r);
            leaves[i] = r.leaves.size();
            EXPECT_GE(seconds, 0.0);
            std::lock_guard lock(mutex);
            buffers.insert(&r);
        });
        for (size_t i = 0; i < specs.size(); ++i) {
            EXPECT_EQ(hashes[i], hashTree(held[i])) << "tree " << i << " on " << threads << " threads";
            EXPECT_EQ(leaves[i], held[i].leaves.size());
        }
        // One buffer per worker, never one per tree.
        EXPECT_LE(buffers.size(), size_t(threads)) << threads << " threads";
    }
}

} // namespace
