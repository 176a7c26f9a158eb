#include "sketch_hosts.h"

#include "sketch_mesh.h"

#include <algorithm>

namespace sketch {

std::vector<growth::SeedBranch> hostSeeds(const SketchTree& tree, const std::vector<growth::Volume>& volumes)
{
    std::vector<growth::SeedBranch> seeds(tree.branches.size());
    const std::vector<int> index = indexById(tree);
    for (size_t i = 0; i < tree.branches.size(); ++i) {
        const SketchBranch& b = tree.branches[i];
        growth::SeedBranch& s = seeds[i];
        s.nodes = branchNodes(*b.shape);
        s.parent = b.parent < index.size() ? index[b.parent] : -1;
        s.level = s.parent < 0 ? 0 : uint8_t(std::min(255, seeds[size_t(s.parent)].level + 1));
        s.volume = -1;
        if (b.kind == BranchKind::Predicted || s.nodes.size() < 2)
            continue;
        for (size_t v = volumes.size(); v-- > 0;)
            if (growth::contains(volumes[v], s.nodes.back().position)) {
                s.volume = int(v);
                break;
            }
    }
    return seeds;
}

} // namespace sketch
