// Reports of grown trees: the per-tree table and the JSON object `sylva grow --json` prints (its key
// names are a contract other tools read), and the terminal progress bar.
#pragma once

#include "growth/tree_builder.h"

#include <cstdint>
#include <string>
#include <vector>

namespace sylva {

struct TreeReport {
    uint32_t id = 0;
    std::string species;
    growth::TreeStats stats;
    uint64_t hash = 0;
    uint64_t skeletonHash = 0;
    double milliseconds = 0; // time to grow, mesh and leaf this tree (shared templates: once)
    int variant = -1;
};

// One line per tree and a totals line.
void printTreeTable(const std::vector<TreeReport>& trees, double seconds, int threads);
// Totals only.
void printTreeSummary(const std::vector<TreeReport>& trees, double seconds, int threads);
// {"trees": [{"id", "species", "branches", "internodes", "leaves", "vertices", "triangles", "hash",
//  "skeleton_hash", "ms", "budgetReached"}...], "seconds", "threads", totals}
void printTreeJson(const std::vector<TreeReport>& trees, double seconds, int threads);

// "0x" and 16 hex digits.
std::string hexHash(uint64_t hash);

// A progress bar on stderr when it is a terminal (silent otherwise). Thread-compatible: call update()
// from one thread at a time.
class ProgressBar {
public:
    explicit ProgressBar(std::string label);
    void update(size_t done, size_t total);
    void finish();

private:
    std::string label_;
    bool enabled_;
    int lastPermille_ = -1;
};

} // namespace sylva
