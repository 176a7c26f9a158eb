#include "leaves.h"

#include "frame_math.h"
#include "rng.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace growth {

using detail::packColor;
using detail::quatFromBasis;

namespace {

constexpr uint64_t kLeafStream = 0x1eaf;
constexpr float kPi = 3.14159265358979f;
constexpr float kOuterFraction = 0.7f; // leaves sit on the outer 70% of a terminal branch
constexpr float kInnerShade = 0.55f;   // brightness of a leaf on the volume's axis, 1 at its wall
constexpr float kCosTilt = 0.6967067f; // a leaf's stalk-to-tip axis is 0.8 rad from its branch:
constexpr float kSinTilt = 0.7173561f; // cos(0.8), sin(0.8)

} // namespace

void placeLeaves(const Skeleton& skeleton, const TreeSpec& spec, std::vector<LeafInstance>& out)
{
    out.clear();
    for (const Branch& br : skeleton.branches) {
        if (br.childCount != 0 || br.level == 0 || br.nodeCount < 2)
            continue;
        const Volume& volume = spec.volumes[size_t(br.volume)];
        const LeafParams& lp = volume.params.leaves;
        if (lp.perBranch <= 0)
            continue;
        const Node* n = skeleton.begin(br);
        const float total = n[br.nodeCount - 1].arc;
        Pcg32 rng(hash64(br.seed, kLeafStream));
        uint32_t j = 0, frameOf = UINT32_MAX;
        glm::vec3 tangent(0), e1(0), e2(0);
        for (int i = 0; i < lp.perBranch; ++i) {
            float u = rng.uniform();
            float azimuth = rng.uniform(0.0f, 2.0f * kPi);
            float scale = rng.uniform(0.8f, 1.2f);
            float shade = 1.0f + lp.colorJitter * rng.uniform(-1.0f, 1.0f);
            float arc = total * (1.0f - kOuterFraction + kOuterFraction * (float(i) + u) / float(lp.perBranch));
            while (j + 2 < br.nodeCount && n[j + 1].arc < arc)
                ++j;
            if (frameOf != j) {
                tangent = glm::normalize(n[j + 1].position - n[j].position);
                e1 = detail::perpendicular(tangent);
                e2 = glm::cross(tangent, e1);
                frameOf = j;
            }
            float span = n[j + 1].arc - n[j].arc;
            float t = span > 0 ? std::clamp((arc - n[j].arc) / span, 0.0f, 1.0f) : 0.0f;
            glm::vec3 p = n[j].position + t * (n[j + 1].position - n[j].position);

            // The stalk leaves the branch at 0.8 rad toward a random side; the blade faces outward
            // and up, like a leaf turned to the light.
            glm::vec3 side = std::cos(azimuth) * e1 + std::sin(azimuth) * e2;
            glm::vec3 y = kCosTilt * tangent + kSinTilt * side; // unit: tangent and side are orthonormal
            glm::vec3 zGuess = glm::vec3(0, 1, 0) - y.y * y;
            float zl = glm::length(zGuess);
            glm::vec3 z = zl > 1e-4f ? zGuess / zl : detail::perpendicular(y);
            glm::vec4 q = quatFromBasis(glm::cross(y, z), y, z);

            LeafInstance leaf;
            leaf.position = p;
            leaf.size = lp.size * scale;
            leaf.orientation = q;
            // Leaves deep inside the crown get less sky: darken them toward the volume's axis (a cheap,
            // baked ambient occlusion; ours).
            AxialCoords c = axialCoords(volume, p);
            float outer = std::clamp(c.radial / std::max(radiusAt(volume, std::clamp(c.s, 0.0f, 1.0f)), 1e-3f), 0.0f, 1.0f);
            float shadeDepth = kInnerShade + (1.0f - kInnerShade) * outer;
            leaf.color = packColor(lp.color * shade * shadeDepth);
            out.push_back(leaf);
        }
    }
}

} // namespace growth
