#include "cli/grow_report.h"

#include <nlohmann/json.hpp>

#include <cinttypes>
#include <cstdio>
#include <unistd.h>

namespace sylva {

std::string hexHash(uint64_t hash)
{
    char buffer[24];
    std::snprintf(buffer, sizeof(buffer), "0x%016" PRIx64, hash);
    return buffer;
}

namespace {

struct Totals {
    size_t branches = 0, internodes = 0, leaves = 0, vertices = 0, triangles = 0;
};

Totals totalsOf(const std::vector<TreeReport>& trees)
{
    Totals t;
    for (const TreeReport& r : trees) {
        t.branches += r.stats.branches;
        t.internodes += r.stats.internodes;
        t.leaves += r.stats.leaves;
        t.vertices += r.stats.vertices;
        t.triangles += r.stats.triangles;
    }
    return t;
}

} // namespace

void printTreeSummary(const std::vector<TreeReport>& trees, double seconds, int threads)
{
    Totals t = totalsOf(trees);
    std::printf("%zu trees: %zu branches, %zu internodes, %zu leaves, %zu vertices, %zu triangles in %.3f s on %d "
                "threads\n",
                trees.size(), t.branches, t.internodes, t.leaves, t.vertices, t.triangles, seconds, threads);
}

void printTreeTable(const std::vector<TreeReport>& trees, double seconds, int threads)
{
    std::printf("%8s  %-12s %8s %10s %8s %9s %10s  %-18s %9s\n", "id", "species", "branches", "internodes", "leaves",
                "vertices", "triangles", "hash", "ms");
    for (const TreeReport& r : trees)
        std::printf("%8u  %-12s %8zu %10zu %8zu %9zu %10zu  %-18s %9.3f%s\n", r.id,
                    r.species.empty() ? "-" : r.species.c_str(), r.stats.branches, r.stats.internodes, r.stats.leaves,
                    r.stats.vertices, r.stats.triangles, hexHash(r.hash).c_str(), r.milliseconds,
                    r.stats.budgetReached ? "  (branch budget reached)" : "");
    printTreeSummary(trees, seconds, threads);
}

void printTreeJson(const std::vector<TreeReport>& trees, double seconds, int threads)
{
    nlohmann::ordered_json out;
    out["trees"] = nlohmann::ordered_json::array();
    for (const TreeReport& r : trees) {
        nlohmann::ordered_json t;
        t["id"] = r.id;
        t["species"] = r.species;
        t["branches"] = r.stats.branches;
        t["internodes"] = r.stats.internodes;
        t["leaves"] = r.stats.leaves;
        t["vertices"] = r.stats.vertices;
        t["triangles"] = r.stats.triangles;
        t["hash"] = hexHash(r.hash);
        t["skeleton_hash"] = hexHash(r.skeletonHash);
        t["ms"] = r.milliseconds;
        t["variant"] = r.variant;
        t["budgetReached"] = r.stats.budgetReached;
        out["trees"].push_back(std::move(t));
    }
    Totals total = totalsOf(trees);
    out["seconds"] = seconds;
    out["threads"] = threads;
    out["tree_count"] = trees.size();
    out["triangles"] = total.triangles;
    out["vertices"] = total.vertices;
    out["leaves"] = total.leaves;
    std::printf("%s\n", out.dump(2).c_str());
}

ProgressBar::ProgressBar(std::string label) : label_(std::move(label)), enabled_(isatty(STDERR_FILENO) == 1) {}

void ProgressBar::update(size_t done, size_t total)
{
    if (!enabled_ || total == 0)
        return;
    int permille = int(done * 1000 / total);
    if (permille / 10 == lastPermille_ / 10 && done != total)
        return;
    lastPermille_ = permille;
    constexpr int kWidth = 40;
    int filled = permille * kWidth / 1000;
    std::fprintf(stderr, "\r%s [%.*s%*s] %zu/%zu", label_.c_str(), filled,
                 "########################################", kWidth - filled, "", done, total);
    std::fflush(stderr);
}

void ProgressBar::finish()
{
    if (enabled_ && lastPermille_ >= 0)
        std::fprintf(stderr, "\n");
}

} // namespace sylva
