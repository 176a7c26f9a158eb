// Determinism: a seed gives one tree, whatever the builder's history, the thread count or the order the
// forest's jobs run in (docs/forest.md: results by input index, one builder per worker).
#include "growth/forest_grower.h"
#include "growth/rng.h"
#include "growth/tree_builder.h"
#include "growth/tree_hash.h"

#include "test_trees.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <string>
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

// Variations on the test trees standing in for a forest's species: other tropisms, budding, light and
// leaves, so that the forest's trees differ in size and in the code paths they take.
TreeSpec speciesTree(int species, uint64_t seed)
{
    switch (species) {
    case 0:
        return oneVolumeTree(seed);
    case 1:
        return twoVolumeTree(seed);
    case 2:
        return independentTree(seed);
    case 3: {
        TreeSpec spec = oneVolumeTree(seed);
        spec.volumes[0].params.gravitropism = -0.5f;
        spec.volumes[0].params.leaves.perBranch = 20;
        spec.volumes[0].params.leaves.size = 0.2f;
        return spec;
    }
    case 4: {
        TreeSpec spec = twoVolumeTree(seed);
        spec.lightDirection = glm::normalize(glm::vec3(1, 0.3f, 0));
        spec.volumes[1].params.phototropism = 0.6f;
        return spec;
    }
    default: {
        TreeSpec spec = independentTree(seed);
        spec.volumes[0].params.firstBuds = {3, 5};
        spec.volumes[0].params.maxLevel = 2;
        return spec;
    }
    }
}

// 36 trees: six species, interleaved, each with seeds derived the way a scene derives them.
std::vector<TreeSpec> mixedForest()
{
    std::vector<TreeSpec> specs;
    for (uint64_t i = 0; i < 36; ++i)
        specs.push_back(speciesTree(int(i % 6), hash64(2024, i)));
    return specs;
}

// Every tree of `specs` built alone, each by a fresh builder: the reference the forest must match.
std::vector<TreeResult> builtOneByOne(const std::vector<TreeSpec>& specs)
{
    std::vector<TreeResult> results(specs.size());
    for (size_t i = 0; i < specs.size(); ++i)
        TreeBuilder().build(specs[i], results[i]);
    return results;
}

// Grows `specs` with ForestGrower on `threads` workers (oneTBB may oversubscribe the machine to get
// them) into `results`, whose old contents the grower reuses.
void growForest(const std::vector<TreeSpec>& specs, int threads, std::vector<TreeResult>& results)
{
    tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, size_t(threads));
    ForestOptions options;
    options.threads = threads;
    ForestGrower().grow(specs, results, options);
}

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b)
{
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// Branch's members add up to 48 bytes: no padding, so comparing its bytes compares its values.
static_assert(sizeof(Branch) == 48);

bool sameSkeleton(const Skeleton& a, const Skeleton& b)
{
    if (!sameBytes(a.branches, b.branches) || a.steps != b.steps || a.budgetReached != b.budgetReached)
        return false;
    // Only the grown nodes: the slots a branch reserved past its last node hold whatever was there.
    for (size_t i = 0; i < a.branches.size(); ++i)
        if (std::memcmp(a.begin(a.branches[i]), b.begin(b.branches[i]), sizeof(Node) * a.branches[i].nodeCount) != 0)
            return false;
    return true;
}

// The two results are the same tree bit for bit: hash, skeleton, bark, leaves and bounds.
void expectSameTree(const TreeResult& expected, const TreeResult& actual, const std::string& what)
{
    EXPECT_EQ(hashTree(actual), hashTree(expected)) << what;
    EXPECT_TRUE(sameSkeleton(actual.skeleton, expected.skeleton)) << what << ": skeleton";
    EXPECT_TRUE(sameBytes(actual.bark.vertices, expected.bark.vertices)) << what << ": bark vertices";
    EXPECT_TRUE(sameBytes(actual.bark.tubes, expected.bark.tubes)) << what << ": bark tubes";
    EXPECT_TRUE(sameBytes(actual.leaves, expected.leaves)) << what << ": leaves";
    EXPECT_EQ(std::memcmp(&actual.boundsMin, &expected.boundsMin, sizeof(glm::vec3)), 0) << what << ": bounds";
    EXPECT_EQ(std::memcmp(&actual.boundsMax, &expected.boundsMax, sizeof(glm::vec3)), 0) << what << ": bounds";
}

// A fixed shuffle of 0..n-1 (Fisher-Yates on our own generator, so it is the same everywhere).
std::vector<size_t> shuffledOrder(size_t n, uint64_t seed)
{
    std::vector<size_t> order(n);
    std::iota(order.begin(), order.end(), size_t(0));
    Pcg32 rng(seed);
    for (size_t i = n - 1; i > 0; --i)
        std::swap(order[i], order[size_t(rng.uniformInt(0, int(i)))]);
    return order;
}

} // namespace

// The pinned hash of the reference tree. It changes only when growth or meshing changes on purpose:
// then update it in the same commit and say why (docs/growth_model.md: pinned defaults).
constexpr uint64_t kPinnedOneVolumeHash = 0x667a50b51db64222ull; // issue 16: the 16-byte leaf instance

TEST(Determinism, OneVolumeTreeHasThePinnedHash)
{
    EXPECT_EQ(hashOf(oneVolumeTree(7)), kPinnedOneVolumeHash) << std::hex << hashOf(oneVolumeTree(7));
}

// The skeleton hash covers branches and nodes only: a change to the bark or the leaves (what a new
// mesh format changes) moves the tree's hash and leaves the skeleton's; a moved node moves both.
TEST(Determinism, TheSkeletonHashIgnoresTheMeshFormats)
{
    TreeBuilder builder;
    TreeResult r;
    builder.build(twoVolumeTree(5), r);
    const uint64_t tree = hashTree(r), skeleton = hashSkeleton(r.skeleton);
    ASSERT_FALSE(r.bark.vertices.empty());
    ASSERT_FALSE(r.leaves.empty());
    r.bark.vertices[0].position[0] ^= 1u;
    r.leaves.pop_back();
    EXPECT_NE(hashTree(r), tree);
    EXPECT_EQ(hashSkeleton(r.skeleton), skeleton);
    const Branch& trunk = r.skeleton.branches[0];
    ASSERT_GE(trunk.nodeCount, 2);
    r.skeleton.nodes[trunk.firstNode + 1].position.y += 0.001f;
    EXPECT_NE(hashSkeleton(r.skeleton), skeleton);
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

TEST(Determinism, TheForestIsTheSameOnOneTwoAndEightThreads)
{
    const std::vector<TreeSpec> specs = mixedForest();
    const std::vector<TreeResult> reference = builtOneByOne(specs);
    std::vector<TreeResult> results;
    for (int threads : {1, 2, 8}) {
        growForest(specs, threads, results);
        ASSERT_EQ(results.size(), specs.size());
        for (size_t i = 0; i < specs.size(); ++i)
            expectSameTree(reference[i], results[i], std::to_string(threads) + " threads, tree " + std::to_string(i));
    }
}

TEST(Determinism, TheForestDoesNotDependOnTheOrderOfItsJobs)
{
    // The same trees submitted reversed and shuffled, grown into buffers that held other trees: each
    // still matches its tree built alone.
    const std::vector<TreeSpec> specs = mixedForest();
    const std::vector<TreeResult> reference = builtOneByOne(specs);
    std::vector<size_t> reversed(specs.size());
    std::iota(reversed.rbegin(), reversed.rend(), size_t(0));
    std::vector<TreeResult> results;
    growForest(specs, 2, results);
    for (const std::vector<size_t>& order : {reversed, shuffledOrder(specs.size(), 5), shuffledOrder(specs.size(), 6)}) {
        std::vector<TreeSpec> permuted;
        for (size_t k : order)
            permuted.push_back(specs[k]);
        growForest(permuted, 8, results);
        ASSERT_EQ(results.size(), specs.size());
        for (size_t j = 0; j < order.size(); ++j)
            expectSameTree(reference[order[j]], results[j], "tree " + std::to_string(order[j]) + " as job " + std::to_string(j));
    }
}

TEST(Determinism, TheSpeciesGiveDifferentTrees)
{
    // Otherwise the forest above would test one tree many times.
    const std::vector<TreeSpec> specs = mixedForest();
    std::vector<uint64_t> hashes;
    for (const TreeSpec& spec : specs)
        hashes.push_back(hashOf(spec));
    std::sort(hashes.begin(), hashes.end());
    EXPECT_EQ(std::unique(hashes.begin(), hashes.end()), hashes.end());
}
