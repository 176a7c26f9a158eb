// What the sylva bench commands share: percentiles as they are reported, and per-phase timing of
// growth, bark meshing and leaf placement on one thread.
#pragma once

#include "growth/tree_builder.h"

#include <chrono>
#include <span>
#include <vector>

namespace sylva {

using BenchClock = std::chrono::steady_clock;

double secondsSince(BenchClock::time_point start);
double millisecondsSince(BenchClock::time_point start);
double millisecondsBetween(BenchClock::time_point start, BenchClock::time_point end);

// Linear interpolation between the closest ranks; 0 for no samples.
double percentile(std::vector<double> samples, double q);
double median(std::vector<double> samples);

struct PhaseSeconds {
    double growth = 0;  // medians over the runs, each run covering every tree
    double meshing = 0;
    double leaves = 0;
};

// Times each phase alone on the calling thread: grow every spec, mesh every result's skeleton, place
// every result's leaves, `runs` times. results[i] must be specs[i] grown.
PhaseSeconds timePhases(std::span<const growth::TreeSpec> specs, std::span<const growth::TreeResult> results, int runs);

} // namespace sylva
