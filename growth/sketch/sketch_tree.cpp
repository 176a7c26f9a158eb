#include "sketch_tree.h"

#include <algorithm>

namespace sketch {
namespace {

constexpr const char* kKindNames[] = {"sketched", "predicted", "picked"};

} // namespace

int findBranch(const SketchTree& tree, uint32_t id)
{
    auto it = std::lower_bound(tree.branches.begin(), tree.branches.end(), id,
                               [](const SketchBranch& b, uint32_t v) { return b.id < v; });
    return it != tree.branches.end() && it->id == id ? int(it - tree.branches.begin()) : -1;
}

std::vector<int> indexById(const SketchTree& tree)
{
    // Up to the largest id, not the last one's: checkSketch indexes a tree read from a file before it
    // has checked that the ids increase (a fuzzed scene with ids 0-7, 28, 9, 10 wrote past the end).
    size_t top = 0;
    for (const SketchBranch& b : tree.branches)
        top = std::max(top, size_t(b.id) + 1);
    std::vector<int> index(top, -1);
    for (size_t i = 0; i < tree.branches.size(); ++i)
        index[tree.branches[i].id] = int(i);
    return index;
}

namespace {

int parentIndex(const std::vector<int>& index, uint32_t parent)
{
    return parent < index.size() ? index[parent] : -1;
}

} // namespace

std::vector<std::vector<int>> childrenOf(const SketchTree& tree)
{
    const std::vector<int> index = indexById(tree);
    std::vector<std::vector<int>> children(tree.branches.size());
    for (size_t i = 0; i < tree.branches.size(); ++i) {
        int p = parentIndex(index, tree.branches[i].parent);
        if (p >= 0)
            children[size_t(p)].push_back(int(i));
    }
    return children;
}

void removeSubtrees(SketchTree& tree, std::vector<char> marked)
{
    marked.resize(tree.branches.size(), 0);
    const std::vector<int> index = indexById(tree);
    // Parents precede children, so one pass in order marks every descendant.
    for (size_t i = 0; i < tree.branches.size(); ++i) {
        if (marked[i] || tree.branches[i].parent == kNoParent)
            continue;
        int p = parentIndex(index, tree.branches[i].parent);
        if (p < 0 || marked[size_t(p)])
            marked[i] = 1;
    }
    size_t out = 0;
    for (size_t i = 0; i < tree.branches.size(); ++i)
        if (!marked[i])
            tree.branches[out++] = std::move(tree.branches[i]);
    tree.branches.resize(out);
    if (findBranch(tree, tree.prediction.branch) < 0)
        tree.prediction = {};
}

const char* kindName(BranchKind kind) { return kKindNames[int(kind)]; }

std::optional<BranchKind> kindFromName(const std::string& name)
{
    for (int i = 0; i < 3; ++i)
        if (name == kKindNames[i])
            return BranchKind(i);
    return std::nullopt;
}

} // namespace sketch
