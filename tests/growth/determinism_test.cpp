#include "growth/tree_builder.h"
#include "growth/tree_hash.h"

#include "test_trees.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <vector>

using namespace growth;
using growth::testing::independentTree;
using growth::testing::oneVolumeTree;
using growth::testing::twoVolumeTree;

namespace {

uint64_t hashOf(const TreeSpec& spec)
{
    TreeBuilder builder;
    TreeResult r;
    builder.build(spec, r);
    return hashTree(r);
}

std::vector<uint64_t> hashesWithThreads(int threads)
{
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
    std::vector<uint64_t> hashes(24);
    tbb::parallel_for(size_t(0), hashes.size(), [&](size_t i) {
        TreeSpec spec = i % 3 == 0 ? oneVolumeTree(i) : i % 3 == 1 ? twoVolumeTree(i) : independentTree(i);
        hashes[i] = hashOf(spec);
    });
    return hashes;
}

} // namespace

// The pinned hash of the reference tree. It changes only when growth or meshing changes on purpose:
// then update it in the same commit and say why (DESIGN.md section 2: pinned defaults).
constexpr uint64_t kPinnedOneVolumeHash = 0xdf15c38e1cfde882ull;

TEST(Determinism, OneVolumeTreeHasThePinnedHash)
{
    EXPECT_EQ(hashOf(oneVolumeTree(7)), kPinnedOneVolumeHash) << std::hex << hashOf(oneVolumeTree(7));
}

TEST(Determinism, AnotherSeedGivesAnotherTree)
{
    EXPECT_NE(hashOf(oneVolumeTree(7)), hashOf(oneVolumeTree(8)));
    EXPECT_NE(hashOf(twoVolumeTree(7)), hashOf(twoVolumeTree(8)));
}

TEST(Determinism, RebuildingWithReusedBuffersGivesTheSameHash)
{
    TreeBuilder builder;
    TreeResult r;
    builder.build(twoVolumeTree(3), r);
    uint64_t first = hashTree(r);
    builder.build(independentTree(4), r);
    builder.build(twoVolumeTree(3), r);
    EXPECT_EQ(hashTree(r), first);
}

TEST(Determinism, OneAndTwoThreadsGiveTheSameTrees)
{
    EXPECT_EQ(hashesWithThreads(1), hashesWithThreads(2));
}
