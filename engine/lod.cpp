#include "lod.h"

#include <meshoptimizer.h>

#include <numeric>

namespace engine {

std::vector<uint32_t> simplifyBark(std::span<const MeshVertex> vertices, std::span<const uint32_t> indices,
                                   float targetFraction, float targetError)
{
    std::vector<uint32_t> out(indices.size());
    size_t target = size_t(float(indices.size() / 3) * targetFraction) * 3;
    size_t n = meshopt_simplify(out.data(), indices.data(), indices.size(), &vertices[0].position.x,
                                vertices.size(), sizeof(MeshVertex), target, targetError, 0, nullptr);
    out.resize(n);
    return out;
}

std::vector<uint32_t> levelOneBark(std::span<const MeshVertex> vertices, std::span<const uint32_t> indices)
{
    return simplifyBark(vertices, indices, 0.1f, 0.02f);
}

void spreadLeaves(std::span<const LeafCard> leaves, LeafCard* out)
{
    const size_t n = leaves.size();
    if (n == 0)
        return;
    // A stride coprime with n visits every leaf once; a large prime jumps across branches.
    size_t stride = 7919;
    while (std::gcd(stride, n) != 1)
        stride += 2;
    size_t j = 0;
    for (size_t i = 0; i < n; ++i) {
        out[i] = leaves[j];
        j = (j + stride) % n;
    }
}

} // namespace engine
