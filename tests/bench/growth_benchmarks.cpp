// Per-phase timings of one default tree: growth, pipe radii, bark meshing, leaves, the whole build.
#include "growth/tree_builder.h"
#include "growth/tree_hash.h"

#include "tests/growth/test_trees.h"

#include <benchmark/benchmark.h>

using namespace growth;

namespace {

// The stacked two-volume test tree, its upper volume a little lower and straighter.
TreeSpec benchTree(uint64_t seed) { return growth::testing::twoVolumeTree(seed, {-1, 10, 0}); }

void BM_Grow(benchmark::State& state)
{
    TreeGrower grower;
    uint64_t seed = 0;
    for (auto _ : state) {
        grower.reset(benchTree(++seed % 64));
        benchmark::DoNotOptimize(grower.grow().nodes.data());
    }
}
BENCHMARK(BM_Grow);

void BM_MeshBark(benchmark::State& state)
{
    TreeGrower grower;
    grower.reset(benchTree(1));
    const Skeleton& sk = grower.grow();
    BarkMesher mesher;
    BarkMesh mesh;
    for (auto _ : state) {
        mesher.mesh(sk, {}, mesh);
        benchmark::DoNotOptimize(mesh.vertices.data());
    }
    state.counters["triangles/s"] =
        benchmark::Counter(double(mesh.triangleCount()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_MeshBark);

void BM_PlaceLeaves(benchmark::State& state)
{
    TreeSpec spec = benchTree(1);
    Skeleton sk = growSkeleton(spec);
    std::vector<Leaf> placed;
    std::vector<LeafInstance> leaves;
    for (auto _ : state) { // placed and packed, as a build does
        placeLeaves(sk, spec, placed);
        packLeaves(placed, leaves);
        benchmark::DoNotOptimize(leaves.data());
    }
}
BENCHMARK(BM_PlaceLeaves);

void BM_BuildTree(benchmark::State& state)
{
    TreeBuilder builder;
    TreeResult result;
    uint64_t seed = 0;
    size_t triangles = 0;
    for (auto _ : state) {
        builder.build(benchTree(++seed % 64), result);
        triangles += statsOf(result).triangles;
    }
    state.counters["triangles/s"] = benchmark::Counter(double(triangles), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BuildTree);

void BM_HashTree(benchmark::State& state)
{
    TreeBuilder builder;
    TreeResult result;
    builder.build(benchTree(1), result);
    for (auto _ : state)
        benchmark::DoNotOptimize(hashTree(result));
}
BENCHMARK(BM_HashTree);

} // namespace

BENCHMARK_MAIN();
