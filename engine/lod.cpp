#include "lod.h"

#include <glm/gtc/packing.hpp>

#include <meshoptimizer.h>

#include <numeric>

namespace engine {

std::vector<uint32_t> simplifyBark(std::span<const glm::vec3> positions, std::span<const uint32_t> indices,
                                   float targetFraction, float targetError)
{
    if (indices.empty() || positions.empty())
        return {}; // a tree without bark (and no positions[0] to point meshoptimizer at)
    std::vector<uint32_t> out(indices.size());
    size_t target = size_t(float(indices.size() / 3) * targetFraction) * 3;
    size_t n = meshopt_simplify(out.data(), indices.data(), indices.size(), &positions[0].x, positions.size(),
                                sizeof(glm::vec3), target, targetError, 0, nullptr);
    out.resize(n);
    return out;
}

namespace {

// The simplifiers measure errors in metres: the positions decoded from their box.
const std::vector<glm::vec3>& decodedPositions(const TreeMeshDesc& mesh)
{
    thread_local std::vector<glm::vec3> positions;
    positions.resize(mesh.vertices.size());
    for (size_t i = 0; i < positions.size(); ++i)
        positions[i] = decodePosition(mesh.vertices[i], mesh.vertexBox);
    return positions;
}

} // namespace

SimplifiedBark simplifiedBark(const TreeMeshDesc& mesh)
{
    SimplifiedBark out;
    if (mesh.writeLevel) { // implied by the caller: nothing to simplify
        mesh.writeLevel(kNearBarkError, out.near);
        mesh.writeLevel(kReducedBarkError, out.reduced);
        return out;
    }
    // The reduced level from the near one: the same bound (errors are measured against the original
    // positions, which both keep), a smaller input.
    const std::vector<glm::vec3>& positions = decodedPositions(mesh);
    thread_local std::vector<uint32_t> scratch;
    const std::span<const uint32_t> indices = mesh.triangleList(scratch);
    out.near = simplifyBark(positions, indices, 0.0f, kNearBarkError);
    out.reduced = simplifyBark(positions, out.near, 0.0f, kReducedBarkError);
    return out;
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

// The sloppy simplifier's grid error is a target, not a bound: at kReducedBarkError the pipe model's
// thicker bark lost a branch tip of 1.4 times the bound (tests/render/lod_test.cpp). Half of it keeps
// the extent within the bound; four fifths does too, with fewer triangles.
constexpr float kQuickGridError = kReducedBarkError * 0.8f;

SimplifiedBark quickSimplifiedBark(const TreeMeshDesc& mesh)
{
    if (mesh.writeLevel) // implied levels are as quick as it gets, and keep their near level
        return simplifiedBark(mesh);
    SimplifiedBark out;
    if (mesh.indexCount() == 0 || mesh.vertices.empty())
        return out;
    const std::vector<glm::vec3>& positions = decodedPositions(mesh);
    thread_local std::vector<uint32_t> scratch;
    const std::span<const uint32_t> indices = mesh.triangleList(scratch);
    out.reduced.resize(indices.size());
    size_t n = meshopt_simplifySloppy(out.reduced.data(), indices.data(), indices.size(), &positions[0].x,
                                      positions.size(), sizeof(glm::vec3), 0, kQuickGridError, nullptr);
    out.reduced.resize(n);
    return out;
}

float meanLeafSize(std::span<const LeafCard> leaves)
{
    double sum = 0;
    for (const LeafCard& l : leaves)
        sum += glm::unpackHalf1x16(l.size);
    return leaves.empty() ? 0.0f : float(sum / double(leaves.size()));
}

} // namespace engine
