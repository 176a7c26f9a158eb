#include "bench/bench_stats.h"

#include <algorithm>

namespace sylva {

double secondsSince(BenchClock::time_point start)
{
    return std::chrono::duration<double>(BenchClock::now() - start).count();
}

double millisecondsSince(BenchClock::time_point start) { return millisecondsBetween(start, BenchClock::now()); }

double millisecondsBetween(BenchClock::time_point start, BenchClock::time_point end)
{
    return std::chrono::duration<double, std::milli>(end - start).count();
}

double percentile(std::vector<double> v, double q)
{
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    double pos = q * double(v.size() - 1);
    size_t i = size_t(pos);
    double f = pos - double(i);
    return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

double median(std::vector<double> v) { return percentile(std::move(v), 0.5); }

PhaseSeconds timePhases(std::span<const growth::TreeSpec> specs, std::span<const growth::TreeResult> results, int runs)
{
    growth::TreeBuilder builder;
    growth::BarkMesh mesh;
    std::vector<growth::Leaf> placed;
    std::vector<growth::LeafInstance> leaves;
    std::vector<double> growRuns, meshRuns, leafRuns;
    for (int run = 0; run < runs; ++run) {
        auto start = BenchClock::now();
        for (const growth::TreeSpec& s : specs) {
            builder.grower().reset(s);
            builder.grower().grow();
        }
        growRuns.push_back(secondsSince(start));
        start = BenchClock::now();
        for (const growth::TreeResult& r : results)
            builder.mesher().mesh(r.skeleton, {}, mesh);
        meshRuns.push_back(secondsSince(start));
        start = BenchClock::now();
        for (size_t i = 0; i < results.size(); ++i) { // placed and packed, as a build does
            growth::placeLeaves(results[i].skeleton, specs[i], placed);
            growth::packLeaves(placed, leaves);
        }
        leafRuns.push_back(secondsSince(start));
    }
    return {median(growRuns), median(meshRuns), median(leafRuns)};
}

} // namespace sylva
