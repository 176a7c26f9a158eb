#include "branch_form.h"

#include "frame_math.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <vector>

namespace growth {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kWhorlJitter = 0.12f; // a bud's height within its whorl: +-6% of the whorl spacing
constexpr float kLeaderAim = 3.0f;    // a whorled trunk's pull toward its top: ten times the usual

} // namespace

TrunkBud trunkBud(const VolumeParams& params, int i, int count, float u, float azimuth)
{
    const int k = params.form.whorl;
    if (k <= 1)
        return {(float(i) + u) / float(count), azimuth};
    const int whorls = (count + k - 1) / k;
    const int w = i / k, m = i % k;
    // The drawn azimuth already turned m phyllotaxis steps past the whorl's first bud: trade them for
    // m even steps around the trunk (the jitters stay).
    const float turn = float(m) * (2.0f * kPi / float(k) - params.phyllotaxis);
    const float fraction = (float(w) + 0.5f + kWhorlJitter * (u - 0.5f)) / float(whorls);
    return {std::clamp(fraction, 0.0f, 1.0f), azimuth + turn};
}

float trunkAim(const VolumeParams& params, float usual) { return params.form.whorl > 1 ? kLeaderAim : usual; }

void droopBranches(Skeleton& skeleton, const TreeSpec& spec)
{
    bool any = false;
    for (const Volume& v : spec.volumes)
        any = any || v.params.form.droop > 0;
    if (!any)
        return;
    std::vector<glm::vec3> drop(skeleton.nodes.size(), glm::vec3(0));
    for (const Branch& br : skeleton.branches) {
        if (br.nodeCount == 0)
            continue;
        Node* n = skeleton.nodes.data() + br.firstNode;
        glm::vec3* d = drop.data() + br.firstNode;
        glm::vec3 base(0);
        if (br.parent >= 0) {
            // The parent's displacement where this branch leaves it (children come after parents).
            const Branch& pb = skeleton.branches[size_t(br.parent)];
            const uint32_t j = std::min<uint32_t>(br.attachNode, pb.nodeCount - 1u);
            const uint32_t k = std::min<uint32_t>(j + 1, pb.nodeCount - 1u);
            const Node* pn = skeleton.nodes.data() + pb.firstNode;
            const float span = pn[k].arc - pn[j].arc;
            const float t = span > 0 ? std::clamp((br.attachArc - pn[j].arc) / span, 0.0f, 1.0f) : 0.0f;
            base = drop[pb.firstNode + j] + t * (drop[pb.firstNode + k] - drop[pb.firstNode + j]);
        }
        float sag = 0;
        if (!br.trunk && br.volume >= 0) {
            const Volume& v = spec.volumes[size_t(br.volume)];
            const float s = std::clamp(axialCoords(v, n[0].position).s, 0.0f, 1.0f);
            sag = v.params.form.droop * (1.0f - s) / std::max(br.length, 1e-3f);
        }
        for (uint32_t j = 0; j < br.nodeCount; ++j)
            d[j] = base - glm::vec3(0, sag * n[j].arc * n[j].arc, 0);
    }
    for (size_t i = 0; i < skeleton.nodes.size(); ++i)
        skeleton.nodes[i].position += drop[i];
    for (const Branch& br : skeleton.branches) {
        Node* n = skeleton.nodes.data() + br.firstNode;
        for (uint32_t j = 0; j + 1 < br.nodeCount; ++j) {
            glm::vec3 step = n[j + 1].position - n[j].position;
            if (glm::length(step) > 1e-7f)
                n[j].normal = detail::transport(n[j].normal, glm::normalize(step));
        }
    }
}

} // namespace growth
