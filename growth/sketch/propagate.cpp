// propagate(): a branch's children copied onto its siblings (thesis Fig. 3.8; docs/sketch-model.md,
// "Propagation").
#include "branch_axis.h"
#include "sketch_edit.h"

namespace sketch {
namespace {

// Appends to `into` a copy of the subtree of `from`'s branch `index`, hung on `parent` and carried by
// `map` (every branch of the subtree by the same map, so their relative angles and lengths stay).
void copySubtree(const SketchTree& from, const std::vector<std::vector<int>>& children, int index, uint32_t parent,
                 const Similarity& map, SketchTree& into)
{
    const SketchBranch& src = from.branches[size_t(index)];
    SketchBranch copy;
    copy.id = into.nextId++;
    copy.parent = parent;
    copy.position = src.position;
    copy.kind = src.kind == BranchKind::Predicted ? BranchKind::Predicted : BranchKind::Picked;
    copy.shape = std::make_shared<const BranchShape>(BranchShape{transformed(src.shape->outline, map), std::nullopt});
    const uint32_t id = copy.id;
    into.branches.push_back(std::move(copy));
    for (int c : children[size_t(index)])
        copySubtree(from, children, c, id, map, into);
}

std::vector<uint32_t> siblingsOf(const SketchTree& tree, const SketchBranch& source)
{
    std::vector<uint32_t> out;
    for (const SketchBranch& b : tree.branches)
        if (b.parent == source.parent && b.id != source.id && b.kind != BranchKind::Predicted)
            out.push_back(b.id);
    return out;
}

} // namespace

EditResult propagate(SketchTree& tree, uint32_t branch)
{
    const int index = findBranch(tree, branch);
    if (index < 0)
        return {false, "branch", "no branch with id " + std::to_string(branch)};
    const SketchBranch& source = tree.branches[size_t(index)];
    if (source.parent == kNoParent)
        return {false, "branch", "the trunk has no siblings to propagate to"};
    if (source.kind == BranchKind::Predicted)
        return {false, "branch", "branch " + std::to_string(branch) + " is a prediction: pick it first"};
    const std::vector<std::vector<int>> children = childrenOf(tree);
    // Its ordinary children, or its predictions when it has only those.
    std::vector<int> copied;
    for (int c : children[size_t(index)])
        if (tree.branches[size_t(c)].kind != BranchKind::Predicted)
            copied.push_back(c);
    if (copied.empty())
        copied = children[size_t(index)];
    if (copied.empty())
        return {false, "branch", "branch " + std::to_string(branch) + " has no children to propagate"};
    const std::vector<uint32_t> siblings = siblingsOf(tree, source);
    if (siblings.empty())
        return {false, "branch", "branch " + std::to_string(branch) + " has no siblings"};

    // Copies come from the tree as it was; the siblings' own children give way to them.
    const SketchTree before = tree;
    const Axis sourceAxis = axisOf(source.shape->outline);
    std::vector<char> gone(tree.branches.size(), 0);
    for (size_t i = 0; i < tree.branches.size(); ++i)
        for (uint32_t s : siblings)
            gone[i] |= tree.branches[i].parent == s;
    removeSubtrees(tree, std::move(gone));
    for (uint32_t s : siblings) {
        const Axis axis = axisOf(before.branches[size_t(findBranch(before, s))].shape->outline);
        const double scale = sourceAxis.length() > 1e-9 ? axis.length() / sourceAxis.length() : 1.0;
        for (int c : copied) {
            double t = before.branches[size_t(c)].position;
            Similarity map{frameAt(sourceAxis, t), frameAt(axis, t), scale};
            copySubtree(before, children, c, s, map, tree);
        }
    }
    tree.prediction.fresh = false;
    return {};
}

} // namespace sketch
