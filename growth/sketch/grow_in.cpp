#include "grow_in.h"

#include "branch_axis.h"

#include <algorithm>

namespace sketch {

SketchTree grownIn(const SketchTree& tree, const GrowIn& g)
{
    SketchTree out = tree;
    if (!g.active())
        return out;
    const float f = std::max(g.fraction, 1e-3f);
    const std::vector<int> index = indexById(tree);
    // The base of each new branch's subtree root, found parent-first.
    std::vector<int> root(tree.branches.size(), -1);
    for (size_t i = 0; i < tree.branches.size(); ++i) {
        const SketchBranch& b = tree.branches[i];
        if (b.id < g.firstId)
            continue;
        int p = b.parent < index.size() ? index[b.parent] : -1;
        root[i] = p >= 0 && root[size_t(p)] >= 0 ? root[size_t(p)] : int(i);
    }
    for (size_t i = 0; i < tree.branches.size(); ++i) {
        if (root[i] < 0)
            continue;
        const Outline& r = tree.branches[size_t(root[i])].shape->outline;
        Frame base;
        base.origin = 0.5 * (r.left[0] + r.right[0]);
        const SketchBranch& b = tree.branches[i];
        out.branches[i] = withShape(b, BranchShape{transformed(b.shape->outline, {base, base, double(f)}), std::nullopt});
    }
    return out;
}

} // namespace sketch
