#include "leaves.h"

#include "frame_math.h"
#include "rng.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace growth {

using detail::packColor;
using detail::quatFromBasis;

namespace {

constexpr uint64_t kLeafStream = 0x1eaf;
constexpr float kPi = 3.14159265358979f;
constexpr float kTerminalStart = 0.1f;   // a terminal branch is leafy beyond 10% of its length ...
constexpr float kInnerStart = 0.3f;      // ... a second-to-last order branch beyond 30%
constexpr float kInnerShade = 0.55f;     // brightness of a leaf on the volume's axis, 1 at its wall
constexpr float kTilt = 0.8f;            // radians from the branch to the stalk
constexpr float kLightPull = 0.35f;      // how far a stalk turns from its tilt toward the light
constexpr float kUpLight = 0.6f;         // the light a leaf turns to: this much up, the rest outward
constexpr float kBaseSize = 1.2f;        // leaf size at the leafy part's inner end ...
constexpr float kTipSize = 0.8f;         // ... and at the tip, times leaves.size
constexpr float kSizeJitter = 0.1f;      // +- relative, per leaf
constexpr float kAzimuthJitter = 0.25f;  // radians, +- per leaf node
constexpr float kHueShift = 0.5f;        // warm/cool shift per leaf, relative to its brightness jitter

// Where a leafy branch's leaves begin, by its height above the tips (0 terminal, 1 the order below).
float leafyStart(uint8_t height, float total)
{
    return total * (height == 0 ? kTerminalStart : kInnerStart);
}

// The point at `arc` along branch nodes n (count nodes), with the internode index it falls in.
struct BranchPoint {
    glm::vec3 position;
    uint32_t internode;
};

BranchPoint pointAt(const Node* n, uint32_t count, float arc)
{
    uint32_t j = 0;
    while (j + 2 < count && n[j + 1].arc < arc)
        ++j;
    float span = n[j + 1].arc - n[j].arc;
    float t = span > 0 ? std::clamp((arc - n[j].arc) / span, 0.0f, 1.0f) : 0.0f;
    return {n[j].position + t * (n[j + 1].position - n[j].position), j};
}

// The direction a leaf at p (axial coordinates c) turns to: up, and out of its volume's axis.
glm::vec3 lightFor(const Volume& v, glm::vec3 p, AxialCoords c)
{
    glm::vec3 out = p - (v.cb + v.axis * (c.s * v.height));
    out.y = 0;
    float ol = glm::length(out);
    glm::vec3 light = glm::vec3(0, kUpLight, 0) + (ol > 1e-4f ? (1.0f - kUpLight) / ol * out : glm::vec3(0));
    return glm::normalize(light);
}

// The card frame of a leaf whose stalk leaves a branch (unit tangent) toward `side`.
glm::vec4 leafOrientation(glm::vec3 tangent, glm::vec3 side, glm::vec3 light)
{
    glm::vec3 y = glm::normalize(std::cos(kTilt) * tangent + std::sin(kTilt) * side + kLightPull * light);
    glm::vec3 zGuess = light - glm::dot(light, y) * y; // the blade faces the light as far as the stalk allows
    float zl = glm::length(zGuess);
    glm::vec3 z = zl > 1e-4f ? zGuess / zl : detail::perpendicular(y);
    return quatFromBasis(glm::cross(y, z), y, z);
}

uint32_t leafColor(const Volume& volume, AxialCoords c, float shade, float variation)
{
    const LeafParams& lp = volume.params.leaves;
    // Leaves deep inside the crown get less sky: darken them toward the volume's axis (a cheap, baked
    // ambient occlusion; ours).
    float outer = std::clamp(c.radial / std::max(radiusAt(volume, std::clamp(c.s, 0.0f, 1.0f)), 1e-3f), 0.0f, 1.0f);
    float depth = kInnerShade + (1.0f - kInnerShade) * outer;
    float hue = kHueShift * lp.colorJitter * (2.0f * variation - 1.0f); // > 0 warmer, < 0 bluer
    glm::vec3 tint(1.0f + hue, 1.0f, 1.0f - hue);
    uint32_t v = uint32_t(std::lround(variation * 255.0f));
    return (packColor(lp.color * tint * (shade * depth)) & 0x00ffffffu) | (v << 24);
}

} // namespace

void placeLeaves(const Skeleton& skeleton, const TreeSpec& spec, std::vector<Leaf>& out, size_t firstBranch)
{
    out.clear();
    const size_t count = skeleton.branches.size();
    // Height above the tips: 0 for a branch without children, else 1 + its children's highest.
    // Children come after their parents, so one backward pass sees them all.
    std::vector<uint8_t> height(count, 0);
    for (size_t b = count; b-- > 0;) {
        const int p = skeleton.branches[b].parent;
        if (p >= 0 && size_t(p) < b)
            height[size_t(p)] = uint8_t(std::max<int>(height[size_t(p)], std::min(height[b] + 1, 2)));
    }
    auto leafy = [&](size_t b) {
        const Branch& br = skeleton.branches[b];
        return b >= firstBranch && br.level >= 1 && br.nodeCount >= 2 && br.volume >= 0 && height[b] <= 1 &&
               spec.volumes[size_t(br.volume)].params.leaves.perBranch > 0;
    };

    // Per volume: the leaves it carries and the leafy length they spread over.
    std::vector<float> leafyLength(spec.volumes.size(), 0.0f), leaves(spec.volumes.size(), 0.0f);
    for (size_t b = 0; b < count; ++b) {
        if (!leafy(b))
            continue;
        const Branch& br = skeleton.branches[b];
        const float total = skeleton.begin(br)[br.nodeCount - 1].arc;
        leafyLength[size_t(br.volume)] += total - leafyStart(height[b], total);
        if (height[b] == 0)
            leaves[size_t(br.volume)] += kLeafGain * float(spec.volumes[size_t(br.volume)].params.leaves.perBranch);
    }

    // A leafy branch's run of leaf nodes: from `first` (a random part of a spacing from its tip) inward
    // by `spacing` while at or beyond `start`.
    struct Run {
        float total, start, spacing;
    };
    auto runOf = [&](size_t b) -> std::optional<Run> {
        const Branch& br = skeleton.branches[b];
        if (!leafy(b) || !(leaves[size_t(br.volume)] > 0) || !(leafyLength[size_t(br.volume)] > 0))
            return std::nullopt;
        const float total = skeleton.begin(br)[br.nodeCount - 1].arc;
        const int perNode = spec.volumes[size_t(br.volume)].params.leaves.perNode;
        return Run{total, leafyStart(height[b], total),
                   float(perNode) * leafyLength[size_t(br.volume)] / leaves[size_t(br.volume)]};
    };

    // Counts first (the same first two draws as below), so `out` is allocated once and exactly.
    size_t leafCount = 0;
    for (size_t b = 0; b < count; ++b)
        if (std::optional<Run> run = runOf(b)) {
            const Branch& br = skeleton.branches[b];
            Pcg32 rng(hash64(br.seed, kLeafStream));
            rng.uniform(); // the azimuth
            size_t nodes = 0;
            for (float arc = run->total - run->spacing * rng.uniform(0.1f, 0.9f); arc >= run->start; arc -= run->spacing)
                nodes++;
            leafCount += nodes * size_t(spec.volumes[size_t(br.volume)].params.leaves.perNode);
        }
    out.reserve(leafCount);

    for (size_t b = 0; b < count; ++b) {
        const std::optional<Run> run = runOf(b);
        if (!run)
            continue;
        const Branch& br = skeleton.branches[b];
        const Volume& volume = spec.volumes[size_t(br.volume)];
        const LeafParams& lp = volume.params.leaves;
        const Node* n = skeleton.begin(br);
        const float total = run->total, start = run->start, spacing = run->spacing;
        Pcg32 rng(hash64(br.seed, kLeafStream));
        float azimuth = rng.uniform(0.0f, 2.0f * kPi);
        // Leaf nodes from the tip inward, the first a random part of a spacing from it.
        for (float arc = total - spacing * rng.uniform(0.1f, 0.9f); arc >= start; arc -= spacing) {
            BranchPoint bp = pointAt(n, br.nodeCount, arc);
            const Node& a = n[bp.internode];
            const Node& c = n[bp.internode + 1];
            glm::vec3 tangent = glm::normalize(c.position - a.position);
            glm::vec3 e1 = detail::transport(a.normal, tangent);
            glm::vec3 e2 = glm::cross(tangent, e1);
            const AxialCoords ac = axialCoords(volume, bp.position);
            glm::vec3 light = lightFor(volume, bp.position, ac);
            const float along = total > start ? (arc - start) / (total - start) : 1.0f;
            azimuth += lp.divergence + kAzimuthJitter * rng.uniform(-1.0f, 1.0f);
            for (int k = 0; k < lp.perNode; ++k) {
                float az = azimuth + 2.0f * kPi * float(k) / float(lp.perNode);
                float scale = (kBaseSize + (kTipSize - kBaseSize) * along) * (1.0f + kSizeJitter * rng.uniform(-1.0f, 1.0f));
                float shade = 1.0f + lp.colorJitter * rng.uniform(-1.0f, 1.0f);
                float variation = rng.uniform();
                glm::vec3 side = std::cos(az) * e1 + std::sin(az) * e2;
                Leaf leaf;
                leaf.position = bp.position;
                leaf.size = lp.size * scale;
                leaf.orientation = leafOrientation(tangent, side, light);
                leaf.color = leafColor(volume, ac, shade, variation);
                out.push_back(leaf);
            }
        }
    }
}

LeafInstance packLeaf(const Leaf& leaf, const VertexBox& box)
{
    LeafInstance p;
    encodePosition(leaf.position, box, p.position);
    p.size = toHalf(leaf.size);
    p.orientation = encodeQuaternion(leaf.orientation);
    p.color = leaf.color;
    return p;
}

Leaf unpackLeaf(const LeafInstance& leaf, const VertexBox& box)
{
    return {leafPosition(leaf, box), leafSize(leaf), decodeQuaternion(leaf.orientation), leaf.color};
}

VertexBox packLeaves(std::span<const Leaf> leaves, std::vector<LeafInstance>& out)
{
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const Leaf& l : leaves) {
        lo = glm::min(lo, l.position);
        hi = glm::max(hi, l.position);
    }
    const VertexBox box = boxOf(lo, hi);
    out.resize(leaves.size());
    for (size_t i = 0; i < leaves.size(); ++i)
        out[i] = packLeaf(leaves[i], box);
    return box;
}

void reboxLeaves(std::span<LeafInstance> leaves, const VertexBox& from, const VertexBox& to)
{
    if (from == to)
        return;
    for (LeafInstance& l : leaves)
        encodePosition(decodePosition(l.position, from), to, l.position);
}

} // namespace growth
